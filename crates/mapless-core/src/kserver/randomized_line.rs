//! Randomized-Line (Theorem 10.1, [4] in the paper; the appendix): n − 1 servers on n unit-spaced
//! points, expected competitive ratio 2^{O(√(log n log log n))} against an oblivious adversary.
//!
//! The algorithm, as the appendix states it (logarithms base 2):
//! - **Step 1**: m = ⌈n / 2^√(log n · log log n)⌉ ([`interval_size`]); the line is cut into
//!   ⌈n/m⌉ intervals I_1, I_2, … of m points (the last possibly shorter), all unmarked.
//! - **Step 2**: C(i) ← 0 for every point (a free start, [`super::WorkFunction`]), C(0) = C(n + 1)
//!   = ∞; after each request at r, C(r) ← min{C(r − 1), C(r + 1)} + 1.
//! - **Step 3**: choose an unmarked interval I_j uniformly at random; run Randomized-Line
//!   recursively inside I_{j−1} ∪ I_j ∪ I_{j+1} (I_0 and the one past the last are empty) until
//!   min_{i ∈ I_j} C(i) > m/2. Base case: double coverage ([`super::DoubleCoverage`]).
//! - **Step 4**: mark every interval with min C ≥ m/2; if one is unmarked, back to Step 3.
//! - **Step 5**: all are marked; back to Step 2.
//!
//! The recursive run on a region is a fresh instance of the same algorithm on that region (its
//! own m, intervals, marks and C, the region's ends at ∞: the appendix's "edge effects"), and
//! so on down to the base case. A level only sees the requests that fall in its region (the
//! hole is inside, so the others cost it nothing); every level's C is updated on every request
//! in its region, and the termination test of Step 3 is made from the outermost level inwards
//! after each request: the outermost level whose chosen interval's minimum passed m/2 marks
//! (Step 4), maybe re-initializes (Step 5), chooses again (Step 3), and everything below it is
//! rebuilt fresh.
//!
//! ## Choices where the appendix leaves one
//! - **Base case**: a region of fewer than `base` points (default 16, the appendix's "for, say,
//!   n ≥ 16") runs lazy double coverage.
//! - **Where in I_j the hole goes** (Step 3 "moves to the chosen interval"): to the point of I_j
//!   with the least C, ties to the point nearest the hole, never onto the request being served.
//!   Why: it is the cheapest place for the offline server among those of I_j, so the recursive
//!   run starts where the requests so far have been fewest; the analysis charges n for the move
//!   whatever the point. If I_j has no point but the request (a one-point last interval), the
//!   nearest other point of the region.
//! - **Step 5 unmarks every interval** (Step 1's initialization): the text says "go back to
//!   Step 2", but Step 3 needs an unmarked interval.
//! - **Step 4 and Step 3 thresholds** are kept as written: an interval is marked at min C ≥ m/2
//!   (integers: 2·min ≥ m) and the recursion ends at min C > m/2 (2·min > m).

use super::{DoubleCoverage, HoleServer};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Step 1's interval size m = ⌈n / 2^√(log₂ n · log₂ log₂ n)⌉ (at least 1; log₂ log₂ n clamped
/// at 0 for n < 4).
pub fn interval_size(n: usize) -> usize {
    let l = (n.max(2) as f64).log2();
    let ll = l.log2().max(0.0);
    let q = 2f64.powf((l * ll).sqrt());
    ((n as f64 / q).ceil() as usize).max(1)
}

/// 2^√(log₂ n · log₂ log₂ n), the theorem's growth (up to the constant in the exponent).
pub fn theorem_growth(n: f64) -> f64 {
    let l = n.max(2.0).log2();
    2f64.powf((l * l.log2().max(0.0)).sqrt())
}

/// The default base-case threshold: regions of fewer points run double coverage.
pub const DEFAULT_BASE: usize = 16;

/// One level of the recursion: Randomized-Line on the region lo..lo + len.
#[derive(Clone, Debug)]
pub struct Level {
    pub lo: usize,
    pub len: usize,
    pub m: usize,
    /// C(i) for the region's points (local index), since this level's last Step 2.
    pub c: Vec<u64>,
    /// Per interval: min C over it.
    pub imin: Vec<u64>,
    pub marked: Vec<bool>,
    /// The interval chosen in Step 3 (0-based: I_{chosen + 1}).
    pub chosen: usize,
    /// Step 2 initializations so far (the first included).
    pub resets: u64,
    /// Step 3 choices so far.
    pub choices: u64,
    /// A serial number, new for every level built (a level rebuilt after its parent's Step 3 is
    /// a new run).
    pub id: u64,
}

impl Level {
    fn new(lo: usize, len: usize, id: u64) -> Level {
        let m = interval_size(len);
        let k = len.div_ceil(m);
        Level { lo, len, m, c: vec![0; len], imin: vec![0; k], marked: vec![false; k], chosen: 0, resets: 1, choices: 0, id }
    }
    pub fn intervals(&self) -> usize {
        self.imin.len()
    }
    /// The interval t's points, global.
    pub fn interval(&self, t: usize) -> std::ops::Range<usize> {
        let a = self.lo + t * self.m;
        a..(a + self.m).min(self.lo + self.len)
    }
    /// The recursion's region for interval t: I_{t−1} ∪ I_t ∪ I_{t+1}, global.
    pub fn region(&self, t: usize) -> std::ops::Range<usize> {
        let a = self.interval(t.saturating_sub(1)).start;
        let b = self.interval((t + 1).min(self.intervals() - 1)).end;
        a..b
    }
    fn contains(&self, r: usize) -> bool {
        r >= self.lo && r < self.lo + self.len
    }
    /// Step 2's update at global r.
    fn update(&mut self, r: usize) {
        let i = r - self.lo;
        let left = if i > 0 { self.c[i - 1] } else { u64::MAX };
        let right = if i + 1 < self.len { self.c[i + 1] } else { u64::MAX };
        let old = self.c[i];
        let new = left.min(right) + 1;
        debug_assert!(new >= old, "C decreased at {r}");
        self.c[i] = new;
        let t = i / self.m;
        if old == self.imin[t] && new > old {
            let iv = self.interval(t);
            self.imin[t] = self.c[iv.start - self.lo..iv.end - self.lo].iter().copied().min().unwrap();
        }
    }
    /// Step 3's end: min C on I_j > m/2.
    fn done(&self) -> bool {
        2 * self.imin[self.chosen] > self.m as u64
    }
    /// Step 4, then Step 5 if every interval is marked.
    fn mark(&mut self) {
        for t in 0..self.intervals() {
            if 2 * self.imin[t] >= self.m as u64 {
                self.marked[t] = true;
            }
        }
        if self.marked.iter().all(|&b| b) {
            self.c.iter_mut().for_each(|v| *v = 0);
            self.imin.iter_mut().for_each(|v| *v = 0);
            self.marked.iter_mut().for_each(|v| *v = false);
            self.resets += 1;
        }
    }
    /// Step 3's choice and the hole's new place (never `avoid`).
    fn choose(&mut self, hole: usize, avoid: Option<usize>, rng: &mut ChaCha8Rng) -> usize {
        let unmarked: Vec<usize> = (0..self.intervals()).filter(|&t| !self.marked[t]).collect();
        self.chosen = unmarked[rng.gen_range(0..unmarked.len())];
        self.choices += 1;
        let key = |p: usize| (self.c[p - self.lo], p.abs_diff(hole));
        let best = self.interval(self.chosen).filter(|&p| Some(p) != avoid).min_by_key(|&p| key(p));
        best.unwrap_or_else(|| {
            self.region(self.chosen).filter(|&p| Some(p) != avoid).min_by_key(|&p| p.abs_diff(hole)).unwrap()
        })
    }
}

/// Randomized-Line on n points.
pub struct RandomizedLine {
    n: usize,
    base: usize,
    hole: usize,
    cost: u64,
    levels: Vec<Level>,
    dc: DoubleCoverage,
    /// Requests served.
    served: u64,
    built: u64,
}

impl RandomizedLine {
    /// n points, the hole at `hole`, the default base case. The first Step 3 choice is made at
    /// the first request (so that construction needs no rng); until then the hole stays.
    pub fn new(n: usize, hole: usize) -> RandomizedLine {
        RandomizedLine::with_base(n, hole, DEFAULT_BASE)
    }

    /// With the base-case threshold `base` (≥ 4): regions of fewer points run double coverage.
    pub fn with_base(n: usize, hole: usize, base: usize) -> RandomizedLine {
        assert!(n >= 2 && hole < n, "hole {hole} on a line of {n} points");
        assert!(base >= 4, "base case threshold {base} < 4");
        RandomizedLine { n, base, hole, cost: 0, levels: vec![], dc: DoubleCoverage::new(n, hole), served: 0, built: 0 }
    }

    /// The recursion's levels, outermost first (empty before the first request or when n < base).
    pub fn levels(&self) -> &[Level] {
        &self.levels
    }
    /// The base case's region (lo, len).
    pub fn base_region(&self) -> (usize, usize) {
        self.dc.region()
    }

    fn move_hole(&mut self, to: usize) {
        self.cost += self.hole.abs_diff(to) as u64;
        self.hole = to;
    }

    /// Build levels below `levels.len()` from region lo..lo + len down to the base case, each new
    /// level making its Step 3 choice (and moving the hole into its chosen interval).
    fn descend(&mut self, mut lo: usize, mut len: usize, avoid: Option<usize>, rng: &mut ChaCha8Rng) {
        loop {
            let progress = self.levels.last().is_none_or(|l| len < l.len);
            if len < self.base || !progress {
                self.dc = DoubleCoverage::on_region(lo, len, self.hole);
                return;
            }
            self.built += 1;
            let mut lvl = Level::new(lo, len, self.built);
            // The hole is in this region; Step 3 chooses among all intervals (all unmarked).
            let to = lvl.choose(self.hole, avoid, rng);
            let reg = lvl.region(lvl.chosen);
            self.levels.push(lvl);
            self.move_hole(to);
            lo = reg.start;
            len = reg.end - reg.start;
        }
    }
}

impl HoleServer for RandomizedLine {
    fn points(&self) -> usize {
        self.n
    }
    fn hole(&self) -> usize {
        self.hole
    }
    fn serve(&mut self, r: usize, rng: &mut ChaCha8Rng) -> u64 {
        assert!(r < self.n, "request {r} off a line of {} points", self.n);
        let before = self.cost;
        self.served += 1;
        if self.served == 1 && self.n >= self.base {
            // The first Step 1–3 (deferred from construction): choose and descend.
            self.descend(0, self.n, Some(r), rng);
        }
        for l in self.levels.iter_mut() {
            if l.contains(r) {
                l.update(r);
            }
        }
        // The outermost level whose Step 3 has ended.
        if let Some(d) = self.levels.iter().position(|l| l.done()) {
            self.levels.truncate(d + 1);
            let l = &mut self.levels[d];
            l.mark();
            let to = l.choose(self.hole, Some(r), rng);
            let reg = l.region(l.chosen);
            self.move_hole(to);
            self.descend(reg.start, reg.end - reg.start, Some(r), rng);
        }
        // The base case sees every request in its region (its virtual configuration moves);
        // it moves the hole only when the hole is on r.
        let c = self.dc.serve(r, rng);
        self.cost += c;
        self.hole = self.dc.hole();
        debug_assert_ne!(self.hole, r);
        self.cost - before
    }
    fn cost(&self) -> u64 {
        self.cost
    }
}
