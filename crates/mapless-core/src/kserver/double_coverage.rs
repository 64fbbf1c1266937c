//! The deterministic base case: double coverage on the line (Chrobak, Karloff, Payne and
//! Vishwanathan, "New results on server problems", [10] in the paper; k-competitive on the
//! line), for the k = len − 1 servers of a region lo..lo + len of the line.
//!
//! **Double coverage** (the *virtual* configuration): a request at r with no server there moves
//! the nearest server on each side of r towards r at equal speed until one of them reaches r;
//! with servers on one side only, the nearest one goes to r. Its servers may come to share a
//! point, so its configuration is not always "one hole".
//!
//! **Choice (the paper leaves it: "any deterministic algorithm will do")**: the algorithm run is
//! the *lazy* version of double coverage, which keeps one hole, as the navigation mapping needs
//! (the hole is the robot's range). Each real server is paired with a virtual one; a request
//! on the real hole moves the real partner of the virtual server that double coverage put on r
//! (when two reach r together, the left one), and nothing else ever moves. Its cost is at most
//! double coverage's (triangle inequality: the potential Σ |real − virtual partner| pays for
//! every real move), so it is k-competitive too. [`DoubleCoverage::virtual_cost`] is double
//! coverage's own cost on the same requests.

use super::HoleServer;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

pub struct DoubleCoverage {
    lo: usize,
    len: usize,
    hole: usize,
    cost: u64,
    vcost: u64,
    /// Virtual server id → its position (global).
    vpos: Vec<usize>,
    /// Position → the virtual servers there.
    at: BTreeMap<usize, Vec<usize>>,
    /// Virtual server id → its index in its position's list (O(1) removal).
    slot: Vec<usize>,
    /// Real point (local index) → the virtual server its real server is paired with
    /// (usize::MAX at the hole).
    partner: Vec<usize>,
    /// Virtual server id → its real server's point (global).
    real_of: Vec<usize>,
}

impl DoubleCoverage {
    /// n points, the hole at `hole`.
    pub fn new(n: usize, hole: usize) -> DoubleCoverage {
        DoubleCoverage::on_region(0, n, hole)
    }

    /// The region lo..lo + len of a longer line (the base case of Randomized-Line), the hole at
    /// `hole` (global). Requests outside the region never reach it (the hole is inside).
    pub fn on_region(lo: usize, len: usize, hole: usize) -> DoubleCoverage {
        assert!(len >= 2 && hole >= lo && hole < lo + len, "hole {hole} outside region {lo}..{}", lo + len);
        let mut dc = DoubleCoverage {
            lo,
            len,
            hole,
            cost: 0,
            vcost: 0,
            vpos: vec![],
            at: BTreeMap::new(),
            slot: vec![],
            partner: vec![usize::MAX; len],
            real_of: vec![],
        };
        for p in lo..lo + len {
            if p != hole {
                let id = dc.vpos.len();
                dc.vpos.push(p);
                dc.real_of.push(p);
                dc.at.entry(p).or_default().push(id);
                dc.slot.push(0);
                dc.partner[p - lo] = id;
            }
        }
        dc
    }

    /// Double coverage's own (virtual) cost so far.
    pub fn virtual_cost(&self) -> u64 {
        self.vcost
    }

    /// The region this instance serves, as (lo, len).
    pub fn region(&self) -> (usize, usize) {
        (self.lo, self.len)
    }

    fn move_virtual(&mut self, id: usize, to: usize) {
        let from = self.vpos[id];
        let v = self.at.get_mut(&from).unwrap();
        let k = self.slot[id];
        v.swap_remove(k);
        if let Some(&moved) = v.get(k) {
            self.slot[moved] = k;
        }
        if v.is_empty() {
            self.at.remove(&from);
        }
        let dest = self.at.entry(to).or_default();
        self.slot[id] = dest.len();
        dest.push(id);
        self.vpos[id] = to;
        self.vcost += from.abs_diff(to) as u64;
    }

    /// Double coverage on r; returns the virtual server that serves r.
    fn virtual_serve(&mut self, r: usize) -> usize {
        if let Some(v) = self.at.get(&r) {
            return v[0];
        }
        let left = self.at.range(..r).next_back().map(|(&p, v)| (p, v[0]));
        let right = self.at.range(r + 1..).next().map(|(&p, v)| (p, v[0]));
        match (left, right) {
            (Some((pl, il)), Some((pr, ir))) => {
                let d = (r - pl).min(pr - r);
                self.move_virtual(il, pl + d);
                self.move_virtual(ir, pr - d);
                if pl + d == r {
                    il
                } else {
                    ir
                }
            }
            (Some((_, i)), None) | (None, Some((_, i))) => {
                self.move_virtual(i, r);
                i
            }
            (None, None) => unreachable!("a region of at least two points has a server"),
        }
    }
}

impl HoleServer for DoubleCoverage {
    fn points(&self) -> usize {
        self.len
    }
    fn hole(&self) -> usize {
        self.hole
    }
    fn serve(&mut self, r: usize, _rng: &mut ChaCha8Rng) -> u64 {
        if r < self.lo || r >= self.lo + self.len {
            return 0;
        }
        let id = self.virtual_serve(r);
        if r != self.hole {
            return 0;
        }
        // Lazy: the real partner of the virtual server on r moves to r.
        let q = self.real_of[id];
        let c = q.abs_diff(r) as u64;
        self.partner[r - self.lo] = id;
        self.partner[q - self.lo] = usize::MAX;
        self.real_of[id] = r;
        self.hole = q;
        self.cost += c;
        c
    }
    fn cost(&self) -> u64 {
        self.cost
    }
}
