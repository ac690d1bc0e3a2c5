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
    for (name, l) in &world.vocab.locations {
        let Some(xy) = l.xy else { continue };
        let (x, y) = px(xy[0], xy[1]);
        let grey = paint([150, 140, 125], 255);
        circle(&mut pm, x, y, 3.0, Some(&grey), None);
        text(
            &mut pm,
            name,
            x - 4.0 * name.len() as f32,
            y + 6.0,
            1.0,
            [130, 120, 105],
        );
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
        // Labels of what stands higher in a stack go above the object, one line per level.
        let level = (p[2] / 0.04).round() as i32;
        let (tag, ty) = if level > 0 && b.shape == Shape::Box {
            (
                format!("{} (level {})", b.name, level + 1),
                y - r - 4.0 - 10.0 * level as f32,
            )
        } else {
            (b.name.clone(), y + r + 4.0)
        };
        text(
            &mut pm,
            &tag,
            x - 4.0 * tag.len() as f32,
            ty,
            1.0,
            [30, 30, 30],
        );
    }
    pm.encode_png()
        .map_err(|e| Error::run(format!("encoding the picture: {e}")))
}
