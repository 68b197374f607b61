//! Plane geometry for the figure-layout tests (the SVG figures of the
//! report, parsed in `tests/paper/report.rs` and measured in the browser by
//! `tests/paper/browser.rs`): axis-aligned boxes, overlap and segment
//! crossing, each with the tolerance its caller needs.

/// An axis-aligned box (x0, y0, x1, y1).
pub type Bx = (f64, f64, f64, f64);

/// Whether boxes a and b overlap by more than `margin` on both axes.
pub fn overlap(a: Bx, b: Bx, margin: f64) -> bool {
    a.0 < b.2 - margin && b.0 < a.2 - margin && a.1 < b.3 - margin && b.1 < a.3 - margin
}

/// Whether the segment p–q passes through the interior of box b for a
/// parameter length over `eps` (Liang–Barsky clipping).
pub fn crosses(p: (f64, f64), q: (f64, f64), b: Bx, eps: f64) -> bool {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (pp, qq) in [(-dx, p.0 - b.0), (dx, b.2 - p.0), (-dy, p.1 - b.1), (dy, b.3 - p.1)] {
        if pp == 0.0 {
            if qq <= 0.0 {
                return false;
            }
        } else {
            let t = qq / pp;
            if pp < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    t1 - t0 > eps
}
