//! Clipping polylines and polygons to the plotting rectangle (plotters clamps points outside
//! a chart's range onto its border, which distorts lines), and splitting them at non-finite
//! break points.

/// A closed rectangle `[x0, x1] × [y0, y1]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

impl Rect {
    /// The part of the segment p–q inside the rectangle (Liang–Barsky), if any.
    fn clip(&self, p: (f64, f64), q: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (den, num) in [
            (-dx, p.0 - self.x0),
            (dx, self.x1 - p.0),
            (-dy, p.1 - self.y0),
            (dy, self.y1 - p.1),
        ] {
            if den == 0.0 {
                if num < 0.0 {
                    return None;
                }
            } else {
                let t = num / den;
                if den < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
            }
        }
        (t0 <= t1).then_some((
            (p.0 + t0 * dx, p.1 + t0 * dy),
            (p.0 + t1 * dx, p.1 + t1 * dy),
        ))
    }

    fn contains(&self, p: (f64, f64)) -> bool {
        (self.x0..=self.x1).contains(&p.0) && (self.y0..=self.y1).contains(&p.1)
    }
}

/// The visible pieces of a polyline: broken at points with a non-finite coordinate and
/// clipped to `rect`. A lone finite point inside the rectangle is kept as a one-point piece.
pub(crate) fn visible_pieces(points: &[(f64, f64)], rect: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = vec![];
    let mut current: Vec<(f64, f64)> = vec![];
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let mut previous: Option<(f64, f64)> = None;
    for p in points {
        if !finite(p) {
            if !current.is_empty() {
                pieces.push(std::mem::take(&mut current));
            }
            previous = None;
            continue;
        }
        match previous {
            None => {
                if rect.contains(*p) {
                    current.push(*p);
                }
            }
            Some(q) => match rect.clip(q, *p) {
                Some((a, b)) => {
                    if current.last() != Some(&a) {
                        if !current.is_empty() {
                            pieces.push(std::mem::take(&mut current));
                        }
                        current.push(a);
                    }
                    current.push(b);
                }
                None => {
                    if !current.is_empty() {
                        pieces.push(std::mem::take(&mut current));
                    }
                }
            },
        }
        previous = Some(*p);
    }
    if !current.is_empty() {
        pieces.push(current);
    }
    pieces
}

/// The pieces of `points` between non-finite break points.
fn split_at_breaks(points: &[(f64, f64)]) -> impl Iterator<Item = &[(f64, f64)]> {
    points
        .split(|p| !(p.0.is_finite() && p.1.is_finite()))
        .filter(|piece| !piece.is_empty())
}

/// The polygons of `points` (broken at non-finite points), each clipped to `rect`
/// (Sutherland–Hodgman); polygons left with fewer than three corners are dropped.
pub(crate) fn visible_polygons(points: &[(f64, f64)], rect: &Rect) -> Vec<Vec<(f64, f64)>> {
    type Edge = (
        fn(&Rect, (f64, f64)) -> bool,
        fn(&Rect, (f64, f64), (f64, f64)) -> (f64, f64),
    );
    let edges: [Edge; 4] = [
        (|r, p| p.0 >= r.x0, |r, p, q| cut_x(p, q, r.x0)),
        (|r, p| p.0 <= r.x1, |r, p, q| cut_x(p, q, r.x1)),
        (|r, p| p.1 >= r.y0, |r, p, q| cut_y(p, q, r.y0)),
        (|r, p| p.1 <= r.y1, |r, p, q| cut_y(p, q, r.y1)),
    ];
    split_at_breaks(points)
        .filter_map(|polygon| {
            let mut poly = polygon.to_vec();
            for (inside, cut) in edges {
                let Some(&last) = poly.last() else {
                    break;
                };
                let mut out = Vec::with_capacity(poly.len() + 4);
                let mut prev = last;
                for &p in &poly {
                    match (inside(rect, prev), inside(rect, p)) {
                        (true, true) => out.push(p),
                        (true, false) => out.push(cut(rect, prev, p)),
                        (false, true) => {
                            out.push(cut(rect, prev, p));
                            out.push(p);
                        }
                        (false, false) => {}
                    }
                    prev = p;
                }
                poly = out;
            }
            (poly.len() >= 3).then_some(poly)
        })
        .collect()
}

/// The point of segment p–q at abscissa x.
fn cut_x(p: (f64, f64), q: (f64, f64), x: f64) -> (f64, f64) {
    (x, p.1 + (q.1 - p.1) * (x - p.0) / (q.0 - p.0))
}

/// The point of segment p–q at ordinate y.
fn cut_y(p: (f64, f64), q: (f64, f64), y: f64) -> (f64, f64) {
    (p.0 + (q.0 - p.0) * (y - p.1) / (q.1 - p.1), y)
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIT: Rect = Rect {
        x0: 0.0,
        x1: 1.0,
        y0: 0.0,
        y1: 1.0,
    };

    #[test]
    fn inside_line_is_kept_whole() {
        let p = vec![(0.1, 0.1), (0.5, 0.5), (0.9, 0.2)];
        assert_eq!(visible_pieces(&p, &UNIT), vec![p]);
    }

    #[test]
    fn a_line_leaving_and_reentering_is_split_and_clipped() {
        let p = [(0.5, 0.5), (1.5, 0.5), (1.5, 0.8), (0.5, 0.8)];
        let pieces = visible_pieces(&p, &UNIT);
        assert_eq!(
            pieces,
            vec![vec![(0.5, 0.5), (1.0, 0.5)], vec![(1.0, 0.8), (0.5, 0.8)]]
        );
    }

    #[test]
    fn nan_breaks_the_line() {
        let p = [
            (0.1, 0.1),
            (0.2, 0.2),
            (f64::NAN, f64::NAN),
            (0.3, 0.3),
            (0.4, 0.4),
        ];
        assert_eq!(visible_pieces(&p, &UNIT).len(), 2);
    }

    #[test]
    fn a_polygon_is_cut_to_the_rectangle() {
        let square = [(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (0.5, 1.5)];
        let clipped = visible_polygons(&square, &UNIT);
        assert_eq!(clipped.len(), 1);
        let area: f64 = {
            let p = &clipped[0];
            (0..p.len())
                .map(|i| {
                    let (a, b) = (p[i], p[(i + 1) % p.len()]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum::<f64>()
                / 2.0
        };
        assert!((area - 0.25).abs() < 1e-12, "{area}");
        assert!(visible_polygons(&[(2.0, 2.0), (3.0, 2.0), (3.0, 3.0)], &UNIT).is_empty());
    }

    #[test]
    fn a_segment_crossing_the_whole_rectangle_is_cut_on_both_sides() {
        let pieces = visible_pieces(&[(-1.0, 0.5), (2.0, 0.5)], &UNIT);
        assert_eq!(pieces, vec![vec![(0.0, 0.5), (1.0, 0.5)]]);
    }
}
