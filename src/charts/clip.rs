//! Clipping polylines to the plot's data rectangle before they are mapped to pixels: plotters
//! does not clip, and far-away points would otherwise saturate pixel coordinates and draw
//! lines across the axes.

type Rect = ((f64, f64), (f64, f64));

/// The parts of the polyline through `points` that lie inside `rect` ((x0, x1), (y0, y1)).
/// Non-finite points break the line; each returned piece has at least two points.
pub(crate) fn clipped_pieces(points: &[(f64, f64)], rect: Rect) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let clipped = if finite(&a) && finite(&b) {
            clip_segment(a, b, rect)
        } else {
            None
        };
        match clipped {
            Some((p, q)) => {
                if current.last() != Some(&p) {
                    flush(&mut current, &mut pieces);
                    current.push(p);
                }
                current.push(q);
                if q != b {
                    flush(&mut current, &mut pieces);
                }
            }
            None => flush(&mut current, &mut pieces),
        }
    }
    flush(&mut current, &mut pieces);
    pieces
}

fn flush(current: &mut Vec<(f64, f64)>, pieces: &mut Vec<Vec<(f64, f64)>>) {
    if current.len() >= 2 {
        pieces.push(std::mem::take(current));
    } else {
        current.clear();
    }
}

/// Liang–Barsky clipping of the segment a→b to the rectangle.
fn clip_segment(a: (f64, f64), b: (f64, f64), rect: Rect) -> Option<((f64, f64), (f64, f64))> {
    let ((x0, x1), (y0, y1)) = rect;
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 || t0.is_nan() || t1.is_nan() {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    let p = if t0 > 0.0 { at(t0) } else { a };
    let q = if t1 < 1.0 { at(t1) } else { b };
    (p.0.is_finite() && q.0.is_finite() && p.1.is_finite() && q.1.is_finite()).then_some((p, q))
}

#[cfg(test)]
mod tests {
    use super::*;

    const UNIT: Rect = ((0.0, 1.0), (0.0, 1.0));

    #[test]
    fn inside_polyline_is_one_piece() {
        let pts = [(0.1, 0.1), (0.5, 0.9), (0.9, 0.2)];
        assert_eq!(clipped_pieces(&pts, UNIT), vec![pts.to_vec()]);
    }

    #[test]
    fn excursions_outside_split_the_line_at_the_border() {
        let pts = [(0.0, 0.5), (0.5, 0.5), (0.5, 3.0), (0.8, 0.5), (1.0, 0.5)];
        let pieces = clipped_pieces(&pts, UNIT);
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0], vec![(0.0, 0.5), (0.5, 0.5), (0.5, 1.0)]);
        let (x, y) = pieces[1][0];
        assert!((y - 1.0).abs() < 1e-12 && (x - (0.5 + 0.3 * 2.0 / 2.5)).abs() < 1e-12);
        assert_eq!(pieces[1].last(), Some(&(1.0, 0.5)));
    }

    #[test]
    fn non_finite_points_break_and_far_points_clip() {
        let pts = [
            (0.1, 0.1),
            (0.2, 0.2),
            (f64::NAN, 0.0),
            (0.3, 0.3),
            (1e300, 0.3),
        ];
        let pieces = clipped_pieces(&pts, UNIT);
        assert_eq!(
            pieces,
            vec![vec![(0.1, 0.1), (0.2, 0.2)], vec![(0.3, 0.3), (1.0, 0.3)]]
        );
        assert!(clipped_pieces(&[(2.0, 2.0), (3.0, 3.0)], UNIT).is_empty());
        assert!(clipped_pieces(&[(0.5, 0.5)], UNIT).is_empty());
    }
}
