//! An index of a large polygon's edges (a maze wall has hundreds): a uniform grid over the
//! polygon's box, each cell listing the edges whose boxes meet it. It only *prefilters*: the
//! shape's queries ([`super::polygon`]) run their exact tests on the edges it returns, in
//! increasing edge order, so their answers are those of the linear scan over every edge
//! (`tests/edge_index.rs` checks them equal on random polygons and mazes).
//!
//! **Why the prefilter loses no edge.** The cell of a coordinate is `floor((x − min) / size)`,
//! clamped, a monotone function of x in floating point (subtraction and division by a positive
//! number round monotonically). An edge is listed in every cell from the cell of its box's low
//! corner to that of its high corner, so an edge whose closed box holds a point y is listed in
//! y's cell. A query returns the edges of a superset of the cells its points lie in: a point
//! query its one cell; a segment query, for each row of cells its y-range meets, the cells its
//! x-range meets within that row widened by half a row on either side and by one cell on
//! either end, far more than the rounding of the row's bounds (a few ulps; the grid is not
//! built when a cell is below 10⁻⁶ of the coordinates' magnitude, see [`EdgeGrid::build`]).
//! Every edge the exact tests could report (one that crosses the motion or holds a point of
//! it) has a point on the segment, hence is returned.

use crate::geom::{p2, P2};

/// Polygons with fewer edges keep the linear scan (the grid costs more than it saves).
pub(crate) const MIN_EDGES: usize = 48;

#[derive(Debug)]
pub(crate) struct EdgeGrid {
    min: P2,
    size: P2,
    nx: usize,
    ny: usize,
    /// Cell c's edges are `items[start[c]..start[c + 1]]`, increasing.
    start: Vec<u32>,
    items: Vec<u32>,
}

impl EdgeGrid {
    /// The grid of the closed boundary `v` (edge k from v[k] to v[k+1]), about one cell per
    /// edge; `None` when the polygon is small or degenerate, or its cells would be too small
    /// for the coordinates' magnitude (then the rounding margin argument above needs care we
    /// do not take: the linear scan is used).
    pub(crate) fn build(v: &[P2]) -> Option<EdgeGrid> {
        let n = v.len();
        if n < MIN_EDGES {
            return None;
        }
        let (mut lo, mut hi) = (v[0], v[0]);
        for &p in v {
            lo = p2(lo.x.min(p.x), lo.y.min(p.y));
            hi = p2(hi.x.max(p.x), hi.y.max(p.y));
        }
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        if !(w > 0.0 && h > 0.0) || !w.is_finite() || !h.is_finite() {
            return None;
        }
        // About n cells, shaped like the box.
        let nx = ((n as f64 * w / h).sqrt().round() as usize).clamp(1, 4096);
        let ny = ((n as f64 * h / w).sqrt().round() as usize).clamp(1, 4096);
        let size = p2(w / nx as f64, h / ny as f64);
        let mag = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
        if size.x.min(size.y) < 1e-6 * mag {
            return None;
        }
        let mut g = EdgeGrid { min: lo, size, nx, ny, start: vec![0; nx * ny + 1], items: vec![] };
        let cells: Vec<(usize, usize, usize, usize)> = (0..n)
            .map(|k| {
                let (a, b) = (v[k], v[(k + 1) % n]);
                (g.cx(a.x.min(b.x)), g.cx(a.x.max(b.x)), g.cy(a.y.min(b.y)), g.cy(a.y.max(b.y)))
            })
            .collect();
        let mut count = vec![0u32; nx * ny];
        for &(x0, x1, y0, y1) in &cells {
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    count[iy * nx + ix] += 1;
                }
            }
        }
        for c in 0..nx * ny {
            g.start[c + 1] = g.start[c] + count[c];
        }
        let mut fill: Vec<u32> = g.start[..nx * ny].to_vec();
        g.items = vec![0; g.start[nx * ny] as usize];
        for (k, &(x0, x1, y0, y1)) in cells.iter().enumerate() {
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let c = iy * nx + ix;
                    g.items[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
        }
        Some(g)
    }

    #[inline]
    fn cx(&self, x: f64) -> usize {
        cell_index(x, self.min.x, self.size.x, self.nx)
    }
    #[inline]
    fn cy(&self, y: f64) -> usize {
        cell_index(y, self.min.y, self.size.y, self.ny)
    }
    #[inline]
    fn cell(&self, ix: usize, iy: usize) -> &[u32] {
        let c = iy * self.nx + ix;
        &self.items[self.start[c] as usize..self.start[c + 1] as usize]
    }

    /// The edges whose boxes may hold x (those listed in x's cell), increasing.
    #[inline]
    pub(crate) fn at_point(&self, x: P2) -> &[u32] {
        self.cell(self.cx(x.x), self.cy(x.y))
    }

    /// Walk the cells that may hold a point of the closed segment p→q, band by band from p
    /// (a band: a row of cells, or a column when the motion is more horizontal than
    /// vertical), calling `f(edges, t_next)` for each cell; `t_next` is below the parameter
    /// along p→q of every point of the segment in the bands not yet walked, by a quarter of
    /// a band (so a float parameter of an edge met there, a few ulps off its real one, is
    /// still above it). `f` returns true to stop. An edge may be passed more than once.
    pub(crate) fn walk(&self, p: P2, q: P2, mut f: impl FnMut(&[u32], f64) -> bool) {
        let (dx, dy) = (q.x - p.x, q.y - p.y);
        // Major axis: the one the motion moves more along (its bands are crossed in order).
        let rows = dy.abs() >= dx.abs();
        let (pm, qm, pn, qn, dm, dn) = if rows { (p.y, q.y, p.x, q.x, dy, dx) } else { (p.x, q.x, p.y, q.y, dx, dy) };
        let (mmin, msize, nmin, nsize) =
            if rows { (self.min.y, self.size.y, self.min.x, self.size.x) } else { (self.min.x, self.size.x, self.min.y, self.size.y) };
        let (nm, nn) = if rows { (self.ny, self.nx) } else { (self.nx, self.ny) };
        let band = |v: f64| cell_index(v, mmin, msize, nm);
        let minor = |v: f64| cell_index(v, nmin, nsize, nn);
        let (b0, b1) = (band(pm), band(qm));
        let up = b1 >= b0;
        let count = if up { b1 - b0 } else { b0 - b1 };
        let (mlo, mhi) = (pm.min(qm), pm.max(qm));
        for i in 0..=count {
            let b = if up { b0 + i } else { b0 - i };
            // The segment's minor range over the band widened by half a band either side.
            let (n0, n1) = if count == 0 || dm == 0.0 {
                (pn.min(qn), pn.max(qn))
            } else {
                let ya = (mmin + (b as f64 - 0.5) * msize).max(mlo);
                let yb = (mmin + (b as f64 + 1.5) * msize).min(mhi);
                let ta = ((ya - pm) / dm).clamp(0.0, 1.0);
                let tb = ((yb - pm) / dm).clamp(0.0, 1.0);
                let (xa, xb) = (pn + ta * dn, pn + tb * dn);
                (xa.min(xb), xa.max(xb))
            };
            let t_next = if i == count {
                f64::INFINITY
            } else if up {
                (mmin + (b as f64 + 0.75) * msize - pm) / dm
            } else {
                (mmin + (b as f64 + 0.25) * msize - pm) / dm
            };
            let (c0, c1) = (minor(n0).saturating_sub(1), (minor(n1) + 1).min(nn - 1));
            let mut stop = false;
            for c in c0..=c1 {
                let (ix, iy) = if rows { (c, b) } else { (b, c) };
                stop |= f(self.cell(ix, iy), t_next);
            }
            if stop {
                return;
            }
        }
    }
}

/// The cell of coordinate v on an axis of `n` cells of `size` from `min`: floor((v − min) / size)
/// clamped to 0..n, monotone in v (the prefilter's argument in the module doc).
#[inline]
fn cell_index(v: f64, min: f64, size: f64, n: usize) -> usize {
    let c = ((v - min) / size).floor();
    if c.is_nan() || c < 0.0 {
        0
    } else {
        (c as usize).min(n - 1)
    }
}
