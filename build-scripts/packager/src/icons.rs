//! `model.png`, the icon a modelling tool shows for an FMU (FMI 2.0
//! §2.3: a file at the archive's root, ideally 100 x 100 pixels): a small
//! drawing of what the component is, drawn here with tiny-skia so the
//! icons are built like everything else.

use crate::Error;
use tiny_skia::{Color, FillRule, LineCap, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// What an icon shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Icon {
    /// A braided muscle pulling a lever about a pivot (the muscle plants).
    Muscle,
    /// The muscle with the two arcs of a network link (a bench proxy).
    Proxy,
    /// A feedback loop: summing junction, controller block, return path.
    Controller,
    /// Axes with a smooth step and a sine (signal sources).
    Signal,
    /// A block with an input and an output arrow (any other model).
    Block,
    /// A delayed first-order step response (identified models).
    Response,
}

const SIZE: u32 = 100;

fn paint(rgb: (u8, u8, u8)) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(rgb.0, rgb.1, rgb.2, 255));
    p.anti_alias = true;
    p
}

const INK: (u8, u8, u8) = (40, 40, 40);
const ACCENT: (u8, u8, u8) = (200, 30, 30);
const BLUE: (u8, u8, u8) = (30, 90, 200);

struct Canvas {
    px: Pixmap,
}

impl Canvas {
    fn new() -> Result<Canvas, Error> {
        let mut px = Pixmap::new(SIZE, SIZE).ok_or_else(|| Error::Invalid("cannot allocate the icon".into()))?;
        px.fill(Color::WHITE);
        Ok(Canvas { px })
    }

    fn line(&mut self, pts: &[(f32, f32)], rgb: (u8, u8, u8), width: f32) {
        let mut pb = PathBuilder::new();
        for (k, &(x, y)) in pts.iter().enumerate() {
            if k == 0 { pb.move_to(x, y) } else { pb.line_to(x, y) }
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke { width, line_cap: LineCap::Round, ..Stroke::default() };
            self.px.stroke_path(&path, &paint(rgb), &stroke, Transform::identity(), None);
        }
    }

    fn circle(&mut self, x: f32, y: f32, r: f32, rgb: (u8, u8, u8), fill: bool) {
        if let Some(path) = PathBuilder::from_circle(x, y, r) {
            if fill {
                self.px.fill_path(&path, &paint(rgb), FillRule::Winding, Transform::identity(), None);
            } else {
                self.px.stroke_path(&path, &paint(rgb), &Stroke { width: 2.5, ..Stroke::default() }, Transform::identity(), None);
            }
        }
    }

    fn rect(&mut self, x: f32, y: f32, w: f32, h: f32, rgb: (u8, u8, u8)) {
        self.line(&[(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)], rgb, 2.5);
    }

    fn arrow(&mut self, from: (f32, f32), to: (f32, f32), rgb: (u8, u8, u8)) {
        self.line(&[from, to], rgb, 2.5);
        let (dx, dy) = (to.0 - from.0, to.1 - from.1);
        let n = (dx * dx + dy * dy).sqrt().max(1e-3);
        let (ux, uy) = (dx / n, dy / n);
        let (hx, hy) = (to.0 - 7.0 * ux, to.1 - 7.0 * uy);
        self.line(&[(hx - 4.0 * uy, hy + 4.0 * ux), to, (hx + 4.0 * uy, hy - 4.0 * ux)], rgb, 2.5);
    }

    /// A spindle-shaped muscle between two points with its braid.
    fn muscle(&mut self, top: (f32, f32), bottom: (f32, f32), half_width: f32) {
        let n = 24;
        let at = |k: usize, side: f32| {
            let s = k as f32 / n as f32;
            let w = half_width * (std::f32::consts::PI * s).sin();
            (top.0 + side * w, top.1 + (bottom.1 - top.1) * s)
        };
        let left: Vec<_> = (0..=n).map(|k| at(k, -1.0)).collect();
        let right: Vec<_> = (0..=n).map(|k| at(k, 1.0)).collect();
        // The braid: helices crossing from one side to the other.
        for k in (0..n).step_by(4) {
            self.line(&[left[k], right[(k + 4).min(n)]], BLUE, 1.2);
            self.line(&[right[k], left[(k + 4).min(n)]], BLUE, 1.2);
        }
        self.line(&left, INK, 2.5);
        self.line(&right, INK, 2.5);
    }

    fn png(self) -> Result<Vec<u8>, Error> {
        self.px.encode_png().map_err(|e| Error::Invalid(format!("model.png: {e}")))
    }
}

/// The icon as PNG bytes.
pub fn png(icon: Icon) -> Result<Vec<u8>, Error> {
    let mut c = Canvas::new()?;
    match icon {
        Icon::Muscle | Icon::Proxy => {
            // Ceiling, muscle, lever on a pivot.
            c.line(&[(10.0, 10.0), (60.0, 10.0)], INK, 3.0);
            c.muscle((35.0, 12.0), (35.0, 62.0), 11.0);
            c.line(&[(35.0, 62.0), (35.0, 70.0)], INK, 2.5);
            c.line(&[(15.0, 78.0), (88.0, 66.0)], ACCENT, 4.0);
            c.line(&[(35.0, 70.0), (35.0, 74.7)], INK, 2.5);
            c.circle(60.0, 71.8, 4.0, INK, true);
            c.line(&[(52.0, 90.0), (60.0, 74.0), (68.0, 90.0), (52.0, 90.0)], INK, 2.5);
            if icon == Icon::Proxy {
                for r in [10.0, 18.0] {
                    let arc: Vec<(f32, f32)> = (0..=12)
                        .map(|k| {
                            let a = -0.9 + 1.8 * k as f32 / 12.0;
                            (72.0 + r * a.cos(), 30.0 + r * a.sin())
                        })
                        .collect();
                    c.line(&arc, BLUE, 2.5);
                }
                c.circle(72.0, 30.0, 3.0, BLUE, true);
            }
        }
        Icon::Controller => {
            c.arrow((6.0, 40.0), (22.0, 40.0), INK);
            c.circle(28.0, 40.0, 6.0, INK, false);
            c.arrow((34.0, 40.0), (46.0, 40.0), INK);
            c.rect(46.0, 28.0, 28.0, 24.0, ACCENT);
            c.arrow((74.0, 40.0), (94.0, 40.0), INK);
            c.line(&[(84.0, 40.0), (84.0, 72.0), (28.0, 72.0)], INK, 2.5);
            c.arrow((28.0, 72.0), (28.0, 47.0), INK);
        }
        Icon::Signal => {
            c.line(&[(10.0, 10.0), (10.0, 90.0), (92.0, 90.0)], INK, 2.5);
            let step: Vec<(f32, f32)> = (0..=40)
                .map(|k| {
                    let x = 12.0 + 2.0 * k as f32;
                    (x, 80.0 - 30.0 * (1.0 + ((x - 45.0) / 6.0).tanh()) / 2.0)
                })
                .collect();
            c.line(&step, ACCENT, 3.0);
            let sine: Vec<(f32, f32)> = (0..=40)
                .map(|k| {
                    let x = 12.0 + 2.0 * k as f32;
                    (x, 30.0 - 12.0 * (x / 8.0).sin())
                })
                .collect();
            c.line(&sine, BLUE, 3.0);
        }
        Icon::Block => {
            c.arrow((6.0, 50.0), (28.0, 50.0), INK);
            c.rect(28.0, 30.0, 44.0, 40.0, ACCENT);
            c.arrow((72.0, 50.0), (94.0, 50.0), INK);
        }
        Icon::Response => {
            c.line(&[(10.0, 10.0), (10.0, 90.0), (92.0, 90.0)], INK, 2.5);
            c.line(&[(12.0, 86.0), (26.0, 86.0), (26.0, 20.0), (90.0, 20.0)], BLUE, 2.0);
            let resp: Vec<(f32, f32)> = (0..=40)
                .map(|k| {
                    let x = 12.0 + 2.0 * k as f32;
                    let t = (x - 40.0).max(0.0);
                    (x, 86.0 - 62.0 * (1.0 - (-t / 12.0).exp()))
                })
                .collect();
            c.line(&resp, ACCENT, 3.0);
        }
    }
    c.png()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_icon_is_a_100_pixel_png_with_a_drawing() {
        for icon in [Icon::Muscle, Icon::Proxy, Icon::Controller, Icon::Signal, Icon::Block, Icon::Response] {
            let bytes = png(icon).unwrap();
            assert_eq!(&bytes[1..4], b"PNG");
            let px = Pixmap::decode_png(&bytes).unwrap();
            assert_eq!((px.width(), px.height()), (100, 100));
            let drawn = px.pixels().iter().filter(|p| p.red() < 200 || p.blue() < 200).count();
            assert!(drawn > 300, "{icon:?}: {drawn} pixels drawn");
        }
    }
}
