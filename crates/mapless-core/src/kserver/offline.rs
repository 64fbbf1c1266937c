//! The offline optimum: the appendix's C(i) recurrence (Step 2 of Randomized-Line).
//!
//! C(i) is the least offline cost of serving the requests so far and ending with the hole at
//! point i. After a request at r: C(r) ← min{C(r − 1) + 1, C(r + 1) + 1}, with C(−1) = C(n) =
//! ∞, and every other C(i) is unchanged.
//!
//! Why that is exact: C is 1-Lipschitz (|C(i) − C(i + 1)| ≤ 1) when it starts so (all zeros for
//! a free start, |i − s| for a fixed start s) and the update keeps it so. The true update is
//! C'(j) = min over i ≠ r of C(i) + |i − j| (end at some point other than r, then move the hole
//! to j); for j ≠ r the Lipschitz bound makes i = j the minimum, so C'(j) = C(j); for j = r the
//! best i is a neighbour. The offline optimum of a whole sequence from a fixed start s is the
//! minimum of the final C. `tests/kserver.rs` checks both against brute force on small lines
//! (a dynamic program over hole positions, and Dijkstra over every configuration of n − 1
//! servers, coinciding ones included).

/// The C(i) of the appendix over n points.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WorkFunction {
    c: Vec<u64>,
    /// How many points hold each value (so that the minimum is O(log n) per request).
    hist: std::collections::BTreeMap<u64, usize>,
}

fn histogram(c: &[u64]) -> std::collections::BTreeMap<u64, usize> {
    let mut h = std::collections::BTreeMap::new();
    for &v in c {
        *h.entry(v).or_insert(0) += 1;
    }
    h
}

impl WorkFunction {
    /// Step 2: every C(i) = 0 (the offline server may start anywhere).
    pub fn free_start(n: usize) -> WorkFunction {
        assert!(n >= 2, "a line of n = {n} points has no room for a hole to move");
        WorkFunction { c: vec![0; n], hist: [(0, n)].into() }
    }
    /// A fixed start: C(i) = |i − s|.
    pub fn fixed_start(n: usize, s: usize) -> WorkFunction {
        assert!(n >= 2 && s < n, "start {s} is not a point of a line of {n} points");
        let c: Vec<u64> = (0..n).map(|i| i.abs_diff(s) as u64).collect();
        WorkFunction { hist: histogram(&c), c }
    }
    /// A request at `r`: the recurrence. Returns the old C(r) (the new one is never smaller).
    pub fn request(&mut self, r: usize) -> u64 {
        let n = self.c.len();
        let left = if r > 0 { self.c[r - 1] } else { u64::MAX };
        let right = if r + 1 < n { self.c[r + 1] } else { u64::MAX };
        let old = self.c[r];
        let new = left.min(right) + 1;
        if new != old {
            let k = self.hist.get_mut(&old).unwrap();
            *k -= 1;
            if *k == 0 {
                self.hist.remove(&old);
            }
            *self.hist.entry(new).or_insert(0) += 1;
            self.c[r] = new;
        }
        old
    }
    pub fn values(&self) -> &[u64] {
        &self.c
    }
    pub fn get(&self, i: usize) -> u64 {
        self.c[i]
    }
    /// The offline optimum so far: min over i of C(i).
    pub fn min(&self) -> u64 {
        *self.hist.keys().next().unwrap()
    }
    /// min of C over the points lo..hi.
    pub fn min_on(&self, lo: usize, hi: usize) -> u64 {
        *self.c[lo..hi].iter().min().unwrap()
    }
    pub fn reset(&mut self) {
        self.c.iter_mut().for_each(|v| *v = 0);
        self.hist = [(0, self.c.len())].into();
    }
}

/// The exact offline optimum of `requests` on n points with the hole starting at `start`.
pub fn offline_cost(n: usize, start: usize, requests: &[usize]) -> u64 {
    let mut w = WorkFunction::fixed_start(n, start);
    for &r in requests {
        w.request(r);
    }
    w.min()
}
