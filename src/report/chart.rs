//! The summary as an SVG bar chart: one group of bars per family, one bar
//! per variant, the Wilson 95% interval as an error bar. Only geometry is
//! computed here; the template draws it.

use crate::eval::Row;
use serde::Serialize;

/// Fill colours of the variants, in order (then repeated).
pub const PALETTE: [&str; 8] = [
    "#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#9c755f",
];

#[derive(Serialize)]
pub struct Chart {
    pub width: f64,
    pub height: f64,
    pub bars: Vec<Bar>,
    pub groups: Vec<Label>,
    pub axis: Vec<Tick>,
    pub legend: Vec<Legend>,
}

#[derive(Serialize)]
pub struct Bar {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
    pub err_top: f64,
    pub err_bottom: f64,
    pub cx: f64,
    pub fill: &'static str,
    pub label: String,
}

#[derive(Serialize)]
pub struct Label {
    pub label: String,
    pub x: f64,
}

#[derive(Serialize)]
pub struct Tick {
    pub y: f64,
    pub label: String,
}

#[derive(Serialize)]
pub struct Legend {
    pub label: String,
    pub fill: &'static str,
    pub x: f64,
}

const LEFT: f64 = 44.0;
const TOP: f64 = 28.0;
const PLOT_H: f64 = 180.0;
const BOTTOM: f64 = 26.0;
const BAR_W: f64 = 18.0;
const GROUP_GAP: f64 = 22.0;

/// The chart of `rows` (family x variant), families in first-seen order.
pub fn chart(rows: &[Row], variants: &[String]) -> Chart {
    let mut families: Vec<&str> = vec![];
    for r in rows {
        if !families.contains(&r.family.as_str()) {
            families.push(&r.family);
        }
    }
    let y_of = |rate: f64| TOP + PLOT_H * (1.0 - rate.clamp(0.0, 1.0));
    let group_w = BAR_W * variants.len().max(1) as f64;
    let mut bars = vec![];
    let mut groups = vec![];
    for (gi, f) in families.iter().enumerate() {
        let x0 = LEFT + 10.0 + gi as f64 * (group_w + GROUP_GAP);
        groups.push(Label {
            label: f.to_string(),
            x: x0 + group_w / 2.0,
        });
        for (vi, v) in variants.iter().enumerate() {
            let Some(r) = rows.iter().find(|r| r.family == *f && r.variant == *v) else {
                continue;
            };
            let x = x0 + vi as f64 * BAR_W;
            let y = y_of(r.rate.unwrap_or(0.0));
            bars.push(Bar {
                x: x + 1.0,
                y,
                w: BAR_W - 2.0,
                h: TOP + PLOT_H - y,
                err_top: y_of(r.ci_high.unwrap_or(0.0)),
                err_bottom: y_of(r.ci_low.unwrap_or(0.0)),
                cx: x + BAR_W / 2.0,
                fill: PALETTE[vi % PALETTE.len()],
                label: match (r.rate, r.ci_low, r.ci_high) {
                    (Some(p), Some(lo), Some(hi)) => format!(
                        "{f} / {v}: {}/{} = {:.1}% [{:.1}-{:.1}]{}",
                        r.successes,
                        r.ran(),
                        p * 100.0,
                        lo * 100.0,
                        hi * 100.0,
                        match r.errors {
                            0 => String::new(),
                            n => format!(", {n} errors apart"),
                        }
                    ),
                    _ => format!("{f} / {v}: none ran to an end, {} errors", r.errors),
                },
            });
        }
    }
    let axis = (0..=4)
        .map(|i| Tick {
            y: y_of(i as f64 / 4.0),
            label: format!("{}%", i * 25),
        })
        .collect();
    let mut legend = vec![];
    let mut lx = LEFT;
    for (vi, v) in variants.iter().enumerate() {
        legend.push(Legend {
            label: v.clone(),
            fill: PALETTE[vi % PALETTE.len()],
            x: lx,
        });
        lx += 18.0 + 7.0 * v.chars().count() as f64;
    }
    let width = (LEFT + 10.0 + families.len() as f64 * (group_w + GROUP_GAP)).max(lx + 10.0);
    Chart {
        width: width.ceil(),
        height: TOP + PLOT_H + BOTTOM,
        bars,
        groups,
        axis,
        legend,
    }
}
