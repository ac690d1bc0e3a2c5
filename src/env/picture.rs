//! A top-down picture of the tabletop: the table, the named locations, and
//! every object in its color, drawn bottom to top (tiny-skia; labels in the
//! 8x8 bitmap font of font8x8).

use super::physics::Table;
use super::world::World;
use crate::error::{Error, Result};
use crate::spec::types::Shape;
use font8x8::UnicodeFonts;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// Pixels per metre.
const SCALE: f32 = 1000.0;
/// The pictured area (x, y ranges, metres): the workspace and a margin.
const X: [f32; 2] = [-0.36, 0.36];
const Y: [f32; 2] = [-0.86, -0.14];
/// Height of the title band, pixels.
const TITLE: f32 = 28.0;

fn px(x: f64, y: f64) -> (f32, f32) {
    ((x as f32 - X[0]) * SCALE, TITLE + (Y[1] - y as f32) * SCALE)
}

fn paint(rgb: [u8; 3], alpha: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(rgb[0], rgb[1], rgb[2], alpha));
    p.anti_alias = true;
    p
}

fn darker(c: [u8; 3]) -> [u8; 3] {
    [c[0] / 2, c[1] / 2, c[2] / 2]
}

fn lighter(c: [u8; 3]) -> [u8; 3] {
    [c[0] / 2 + 128, c[1] / 2 + 128, c[2] / 2 + 128]
}

/// Draws text with its top left at (x, y), `size` pixels per font pixel.
fn text(pm: &mut Pixmap, s: &str, x: f32, y: f32, size: f32, rgb: [u8; 3]) {
    let p = paint(rgb, 255);
    let mut cx = x;
    for ch in s.chars() {
        if let Some(glyph) = font8x8::BASIC_FONTS.get(ch) {
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0
                        && let Some(r) = Rect::from_xywh(
                            cx + col as f32 * size,
                            y + row as f32 * size,
                            size,
                            size,
                        )
                    {
                        pm.fill_rect(r, &p, Transform::identity(), None);
                    }
                }
            }
        }
        cx += 8.0 * size;
    }
}

fn circle(
    pm: &mut Pixmap,
    x: f32,
    y: f32,
    r: f32,
    fill: Option<&Paint>,
    stroke: Option<(&Paint, f32)>,
) {
    let Some(path) = PathBuilder::from_circle(x, y, r.max(0.5)) else {
        return;
    };
    if let Some(f) = fill {
        pm.fill_path(&path, f, FillRule::Winding, Transform::identity(), None);
    }
    if let Some((s, w)) = stroke {
        pm.stroke_path(
            &path,
            s,
            &Stroke {
                width: w,
                ..Stroke::default()
            },
            Transform::identity(),
            None,
        );
    }
}

/// Height of a label, pixels (the 8x8 font at scale 1).
const LABEL_H: f32 = 8.0;

/// A label to place near a point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub text: String,
    /// The point it names, pixels.
    pub x: f32,
    pub y: f32,
    /// How far from the point the label must stay (the shape's radius).
    pub clear: f32,
    pub rgb: [u8; 3],
}

impl Label {
    fn width(&self) -> f32 {
        8.0 * self.text.chars().count() as f32
    }

    /// Top-left corners to try, nearest first: below, above, right, left,
    /// then the same further out.
    fn candidates(&self) -> Vec<(f32, f32)> {
        let (w, c) = (self.width(), self.clear + 3.0);
        let mut out = vec![];
        for ring in 0..8 {
            let d = ring as f32 * (LABEL_H + 3.0);
            out.push((self.x - w / 2.0, self.y + c + d));
            out.push((self.x - w / 2.0, self.y - c - LABEL_H - d));
            out.push((self.x + c + d, self.y - LABEL_H / 2.0));
            out.push((self.x - c - d - w, self.y - LABEL_H / 2.0));
            out.push((self.x + c + d, self.y + c + d));
            out.push((self.x - c - d - w, self.y - c - LABEL_H - d));
        }
        out
    }
}

/// A thin line from a label moved away from its point back to the point.
fn leader(pm: &mut Pixmap, l: &Label, at: (f32, f32)) {
    let (cx, cy) = (at.0 + l.width() / 2.0, at.1 + LABEL_H / 2.0);
    let far = ((cx - l.x).powi(2) + (cy - l.y).powi(2)).sqrt();
    if far <= l.clear + 3.0 + LABEL_H * 1.5 {
        return;
    }
    let mut pb = PathBuilder::new();
    pb.move_to(
        cx.clamp(at.0, at.0 + l.width()),
        if l.y < at.1 { at.1 } else { at.1 + LABEL_H },
    );
    pb.line_to(l.x, l.y);
    if let Some(path) = pb.finish() {
        pm.stroke_path(
            &path,
            &paint([90, 90, 90], 160),
            &Stroke {
                width: 1.0,
                ..Stroke::default()
            },
            Transform::identity(),
            None,
        );
    }
}

/// The labels of a table: every object (with its level in a stack) and
/// every named location.
pub fn labels(table: &Table, world: &World) -> Vec<Label> {
    let mut out = vec![];
    for (i, b) in table.bodies.iter().enumerate() {
        let p = table.position(i);
        let (x, y) = px(p[0], p[1]);
        let level = (p[2] / 0.04).round() as i32;
        let text = if level > 0 && b.shape == Shape::Box {
            format!("{} (level {})", b.name, level + 1)
        } else {
            b.name.clone()
        };
        out.push(Label {
            text,
            x,
            y,
            clear: b.half[0] * SCALE,
            rgb: [30, 30, 30],
        });
    }
    for (name, l) in &world.vocab.locations {
        let Some(xy) = l.xy else { continue };
        let (x, y) = px(xy[0], xy[1]);
        out.push(Label {
            text: name.clone(),
            x,
            y,
            clear: 3.0,
            rgb: [110, 100, 85],
        });
    }
    out
}

/// Where each label goes (top-left corners): the first candidate inside the
/// picture (below the title) that overlaps no label placed before it; if
/// none is free, the candidate that overlaps least.
pub fn place(labels: &[Label], width: f32, height: f32) -> Vec<(f32, f32)> {
    let mut placed: Vec<[f32; 4]> = vec![];
    let mut out = vec![];
    for l in labels {
        let w = l.width();
        let inside = |&(x, y): &(f32, f32)| {
            x >= 1.0 && y >= TITLE && x + w <= width - 1.0 && y + LABEL_H <= height - 1.0
        };
        let overlap = |(x, y): (f32, f32)| -> f32 {
            placed
                .iter()
                .map(|r| {
                    let ox = (x + w + 2.0).min(r[2]) - (x - 2.0).max(r[0]);
                    let oy = (y + LABEL_H + 2.0).min(r[3]) - (y - 2.0).max(r[1]);
                    ox.max(0.0) * oy.max(0.0)
                })
                .sum()
        };
        let clamp = |(x, y): (f32, f32)| {
            (
                x.clamp(1.0, (width - 1.0 - w).max(1.0)),
                y.clamp(TITLE, height - 1.0 - LABEL_H),
            )
        };
        let tries: Vec<(f32, f32)> = l.candidates();
        let at = tries
            .iter()
            .copied()
            .find(|c| inside(c) && overlap(*c) == 0.0)
            .unwrap_or_else(|| {
                tries
                    .iter()
                    .copied()
                    .map(clamp)
                    .min_by(|a, b| overlap(*a).total_cmp(&overlap(*b)))
                    .unwrap_or((1.0, TITLE))
            });
        placed.push([at.0, at.1, at.0 + w, at.1 + LABEL_H]);
        out.push(at);
    }
    out
}

/// Renders the table as a PNG.
pub fn render(table: &Table, world: &World, title: &str) -> Result<Vec<u8>> {
    let w = ((X[1] - X[0]) * SCALE) as u32;
    let h = ((Y[1] - Y[0]) * SCALE + TITLE) as u32;
    let mut pm = Pixmap::new(w, h).ok_or_else(|| Error::run("cannot allocate the picture"))?;
    pm.fill(Color::from_rgba8(250, 250, 248, 255));
    // The table top (the workspace).
    let (x0, y0) = px(-0.3, -0.2);
    let (x1, y1) = px(0.3, -0.8);
    if let Some(r) = Rect::from_ltrb(x0, y0, x1, y1) {
        pm.fill_rect(r, &paint([233, 222, 201], 255), Transform::identity(), None);
        let path = PathBuilder::from_rect(r);
        pm.stroke_path(
            &path,
            &paint([170, 150, 120], 255),
            &Stroke {
                width: 2.0,
                ..Stroke::default()
            },
            Transform::identity(),
            None,
        );
    }
    text(&mut pm, title, 8.0, 8.0, 1.5, [40, 40, 40]);
    for l in world.vocab.locations.values() {
        let Some(xy) = l.xy else { continue };
        let (x, y) = px(xy[0], xy[1]);
        let grey = paint([150, 140, 125], 255);
        circle(&mut pm, x, y, 3.0, Some(&grey), None);
    }
    // Bottom to top, so what is on top is drawn last.
    let mut order: Vec<usize> = (0..table.bodies.len()).collect();
    order.sort_by(|&a, &b| table.position(a)[2].total_cmp(&table.position(b)[2]));
    for i in order {
        let b = &table.bodies[i];
        let p = table.position(i);
        let (x, y) = px(p[0], p[1]);
        let color = world
            .vocab
            .objects
            .get(&b.name)
            .and_then(|o| o.color.as_ref())
            .and_then(|c| world.vocab.colors.get(c))
            .copied()
            .unwrap_or([150, 150, 150]);
        let r = b.half[0] * SCALE;
        match b.shape {
            Shape::Bowl => {
                circle(
                    &mut pm,
                    x,
                    y,
                    r,
                    Some(&paint(lighter(color), 255)),
                    Some((&paint(color, 255), 6.0)),
                );
            }
            Shape::Plate => {
                circle(
                    &mut pm,
                    x,
                    y,
                    r,
                    Some(&paint(lighter(color), 255)),
                    Some((&paint(color, 255), 3.0)),
                );
            }
            Shape::Box => {
                let yaw = -(table.yaw(i) as f32);
                let (hx, hy) = (b.half[0] * SCALE, b.half[1] * SCALE);
                let Some(rect) = Rect::from_xywh(-hx, -hy, 2.0 * hx, 2.0 * hy) else {
                    continue;
                };
                let path = PathBuilder::from_rect(rect);
                let t = Transform::from_rotate(yaw.to_degrees()).post_translate(x, y);
                pm.fill_path(&path, &paint(color, 255), FillRule::Winding, t, None);
                pm.stroke_path(
                    &path,
                    &paint(darker(color), 255),
                    &Stroke {
                        width: 1.5,
                        ..Stroke::default()
                    },
                    t,
                    None,
                );
            }
            Shape::Sphere | Shape::Cylinder => {
                circle(
                    &mut pm,
                    x,
                    y,
                    r,
                    Some(&paint(color, 255)),
                    Some((&paint(darker(color), 255), 1.5)),
                );
                if b.shape == Shape::Cylinder && table.tilt(i) < 0.5 {
                    circle(
                        &mut pm,
                        x,
                        y,
                        r * 0.35,
                        Some(&paint([250, 250, 250], 220)),
                        None,
                    );
                }
            }
        }
    }
    // Labels last, on top of every shape, each where it overlaps no other.
    let wanted = labels(table, world);
    for (l, at) in wanted.iter().zip(place(&wanted, w as f32, h as f32)) {
        leader(&mut pm, l, at);
        if let Some(r) = Rect::from_xywh(at.0 - 1.0, at.1 - 1.0, l.width() + 2.0, LABEL_H + 2.0) {
            pm.fill_rect(r, &paint([250, 250, 248], 200), Transform::identity(), None);
        }
        text(&mut pm, &l.text, at.0, at.1, 1.0, l.rgb);
    }
    pm.encode_png()
        .map_err(|e| Error::run(format!("encoding the picture: {e}")))
}
