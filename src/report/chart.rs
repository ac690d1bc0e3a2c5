//! The summary as an SVG chart of horizontal bars: a heading per family, a
//! bar per variant with its name on the left and its rate on the right,
//! the Wilson 95% interval as an error bar. Only geometry is computed
//! here; the template draws it.
//!
//! Labels never overlap, whatever the names: every label has a line (or,
//! wrapped, lines) of its own height, and its width is reserved for it.
//! The chart's text is monospace (style.css), so a label's width is its
//! length in columns times the advance of one; `CH` is that advance with
//! a margin, and wide (CJK) characters count two columns.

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
    /// Where the plot's 0% and 100% are.
    pub plot_x0: f64,
    pub plot_x1: f64,
    pub plot_top: f64,
    pub plot_bottom: f64,
    pub bars: Vec<Bar>,
    pub axis: Vec<Tick>,
    /// Family headings, variant names and rates.
    pub labels: Vec<Text>,
}

#[derive(Serialize)]
pub struct Bar {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
    /// The row's middle, where the error bar is.
    pub cy: f64,
    pub err_low: f64,
    pub err_high: f64,
    /// Whether an interval is drawn (rows where nothing ran have none).
    pub has_err: bool,
    pub fill: &'static str,
    pub title: String,
}

#[derive(Serialize)]
pub struct Tick {
    pub x: f64,
    pub label: String,
}

/// A label: one `<text>` with a `<tspan>` per line.
#[derive(Serialize)]
pub struct Text {
    /// `family`, `variant` or `value`.
    pub class: &'static str,
    pub x: f64,
    /// `start` or `end`.
    pub anchor: &'static str,
    pub lines: Vec<Line>,
    /// The whole label (the lines are it, wrapped).
    pub full: String,
}

#[derive(Serialize)]
pub struct Line {
    /// The baseline.
    pub y: f64,
    pub text: String,
}

/// The font size of the chart's text (style.css says the same).
const FONT: f64 = 11.0;
/// The advance of one column of the 11 px monospace text: 0.602 em in
/// DejaVu Sans Mono, Liberation Mono, Menlo and Consolas, plus a margin.
const CH: f64 = 6.9;
/// The height of a line of text.
const LINE: f64 = 14.0;
const PAD: f64 = 6.0;
/// Above the first family: the axis' labels.
const AXIS_H: f64 = 20.0;
/// A bar's row (at least; a wrapped name makes it taller) and the bar.
const ROW: f64 = 16.0;
const BAR_H: f64 = 11.0;
const GAP: f64 = 8.0;
const PLOT_W: f64 = 240.0;
/// Variant names wrap at this many columns.
const NAME_COLS: usize = 22;
/// A family heading's columns at the least (it wraps at the chart's width).
const HEADING_COLS: usize = 40;
/// `100.0%`.
const VALUE_COLS: usize = 6;

/// The columns a character takes: two for wide (East Asian, emoji), none
/// for combining marks, else one.
fn char_cols(c: char) -> usize {
    let u = c as u32;
    match u {
        0x0300..=0x036F | 0x200B..=0x200F | 0xFE00..=0xFE0F => 0,
        0x1100..=0x115F
        | 0x2E80..=0xA4CF
        | 0xAC00..=0xD7A3
        | 0xF900..=0xFAFF
        | 0xFE30..=0xFE4F
        | 0xFF00..=0xFF60
        | 0xFFE0..=0xFFE6
        | 0x1F300..=0x1FAFF
        | 0x20000..=0x3FFFD => 2,
        _ => 1,
    }
}

fn cols(s: &str) -> usize {
    s.chars().map(char_cols).sum()
}

/// `s` in lines of at most `width` columns, broken after a space, `_`,
/// `-`, `+`, `/`, `.` or `:` where one is in the line, else anywhere.
pub fn wrap(s: &str, width: usize) -> Vec<String> {
    let width = width.max(2);
    let mut lines = vec![];
    let mut rest: Vec<char> = s.chars().collect();
    while cols(&rest.iter().collect::<String>()) > width {
        // The longest prefix that fits.
        let mut used = 0;
        let mut fit = 0;
        for c in &rest {
            let w = char_cols(*c);
            if used + w > width {
                break;
            }
            used += w;
            fit += 1;
        }
        let fit = fit.max(1);
        let cut = rest[..fit]
            .iter()
            .rposition(|c| matches!(c, ' ' | '_' | '-' | '+' | '/' | '.' | ':'))
            .map(|i| i + 1)
            .filter(|&i| i > fit / 3)
            .unwrap_or(fit);
        let line: String = rest[..cut].iter().collect();
        lines.push(line.trim_end().to_string());
        rest.drain(..cut);
        while rest.first() == Some(&' ') {
            rest.remove(0);
        }
    }
    if !rest.is_empty() || lines.is_empty() {
        lines.push(rest.into_iter().collect());
    }
    lines
}

/// The chart of `rows` (family x variant), families in first-seen order.
pub fn chart(rows: &[Row], variants: &[String]) -> Chart {
    let mut families: Vec<&str> = vec![];
    for r in rows {
        if !families.contains(&r.family.as_str()) {
            families.push(&r.family);
        }
    }
    let name_cols = variants
        .iter()
        .map(|v| cols(v))
        .max()
        .unwrap_or(1)
        .clamp(1, NAME_COLS);
    let name_w = name_cols as f64 * CH;
    let plot_x0 = PAD + name_w + GAP;
    let plot_x1 = plot_x0 + PLOT_W;
    let value_x = plot_x1 + GAP;
    let width = (value_x + VALUE_COLS as f64 * CH + PAD).max(2.0 * PAD + HEADING_COLS as f64 * CH);
    let heading_cols = ((width - 2.0 * PAD) / CH).floor() as usize;
    let x_of = |rate: f64| plot_x0 + PLOT_W * rate.clamp(0.0, 1.0);
    // Baselines of `n` lines whose box starts at `top`: the text's middle
    // sits in the middle of each line.
    let baselines = |top: f64, n: usize| -> Vec<f64> {
        (0..n)
            .map(|i| top + i as f64 * LINE + LINE / 2.0 + FONT * 0.35)
            .collect()
    };
    let text = |class, x, anchor, s: &str, lines: Vec<String>, top: f64| Text {
        class,
        x,
        anchor,
        lines: baselines(top, lines.len())
            .into_iter()
            .zip(lines)
            .map(|(y, text)| Line { y, text })
            .collect(),
        full: s.to_string(),
    };

    let mut bars = vec![];
    let mut labels = vec![];
    let mut y = AXIS_H;
    for f in &families {
        let heading = wrap(f, heading_cols);
        let n = heading.len();
        labels.push(text("family", PAD, "start", f, heading, y));
        y += n as f64 * LINE;
        for (vi, v) in variants.iter().enumerate() {
            let Some(r) = rows.iter().find(|r| r.family == *f && r.variant == *v) else {
                continue;
            };
            let name = wrap(v, name_cols);
            let h = ROW.max(name.len() as f64 * LINE);
            let cy = y + h / 2.0;
            // One line of text centred on the bar, more from the row's top.
            let top = if name.len() == 1 { cy - LINE / 2.0 } else { y };
            labels.push(text("variant", PAD + name_w, "end", v, name, top));
            let value = match r.rate {
                Some(p) => format!("{:.1}%", p * 100.0),
                None => "-".into(),
            };
            labels.push(text(
                "value",
                value_x,
                "start",
                &value,
                vec![value.clone()],
                cy - LINE / 2.0,
            ));
            bars.push(Bar {
                x: plot_x0,
                y: cy - BAR_H / 2.0,
                w: (x_of(r.rate.unwrap_or(0.0)) - plot_x0).max(0.0),
                h: BAR_H,
                cy,
                err_low: x_of(r.ci_low.unwrap_or(0.0)),
                err_high: x_of(r.ci_high.unwrap_or(0.0)),
                has_err: r.rate.is_some(),
                fill: PALETTE[vi % PALETTE.len()],
                title: match (r.rate, r.ci_low, r.ci_high) {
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
            y += h;
        }
        y += GAP;
    }
    let axis = (0..=4)
        .map(|i| Tick {
            x: x_of(i as f64 / 4.0),
            label: format!("{}%", i * 25),
        })
        .collect();
    Chart {
        width: width.ceil(),
        height: (y + PAD).ceil(),
        plot_x0,
        plot_x1,
        plot_top: AXIS_H,
        plot_bottom: y - GAP,
        bars,
        axis,
        labels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_breaks_after_separators_and_keeps_every_character() {
        assert_eq!(wrap("short", 22), ["short"]);
        assert_eq!(
            wrap("object+success+scene+human", 16),
            ["object+success+", "scene+human"]
        );
        let long = "a_very_long_variant_name_that_goes_on_and_on";
        let lines = wrap(long, 12);
        assert!(lines.iter().all(|l| cols(l) <= 12), "{lines:?}");
        assert_eq!(lines.concat(), long);
        let word = "x".repeat(30);
        assert_eq!(wrap(&word, 12).concat(), word);
        assert!(wrap("任务任务任务任务", 6).iter().all(|l| cols(l) <= 6));
    }
}
