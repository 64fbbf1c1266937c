//! The k-server problem of §8 and the appendix, as a component in its own right (no robot):
//! k = n − 1 servers on n equally spaced points 0, 1, …, n − 1 of a line, unit spacing.
//!
//! With one point empty, a configuration is the position of the *hole* (the appendix: "we call
//! the point without any server the hole and think of the algorithm as being on the hole
//! position, and having to move when it is hit by a request"). A request at point r costs
//! nothing unless the hole is on r; then some servers move and the hole ends elsewhere. Moving
//! the hole from a to b costs |a − b| (the servers between shift by one, or the server at b
//! goes to a: the same distance).
//!
//! - [`offline`]: the appendix's C(i) recurrence (the work function), exact, for any sequence,
//!   with a free start (Step 2) or a fixed start (the offline optimum of a whole sequence).
//! - [`double_coverage`]: the deterministic base case, double coverage on the line (Chrobak,
//!   Karloff, Payne, Vishwanathan, [10] in the paper), run lazily so the configuration keeps one
//!   hole; a baseline on its own.
//! - [`randomized_line`]: Randomized-Line (Theorem 10.1, [4]), Steps 1–5 as the appendix
//!   states them.
//! - [`requests`]: request-sequence generators (random, adversarial against double coverage,
//!   the sequences the navigation mapping of §8 produces, a drifting corridor).
//!
//! Every online algorithm implements [`HoleServer`]; randomness comes only from the rng it is
//! handed, so a run is reproducible from its seed.

pub mod double_coverage;
pub mod offline;
pub mod randomized_line;
pub mod requests;

pub use double_coverage::DoubleCoverage;
pub use offline::{offline_cost, WorkFunction};
pub use randomized_line::{interval_size, RandomizedLine};

use rand_chacha::ChaCha8Rng;

/// An online algorithm for n − 1 servers on the n points 0..n of a line, seen as its hole.
pub trait HoleServer {
    /// The number of points.
    fn points(&self) -> usize;
    /// Where the hole is now.
    fn hole(&self) -> usize;
    /// Serve a request at point `r` (< [`HoleServer::points`]); returns the cost paid for it.
    /// Afterwards the hole is not on `r`.
    fn serve(&mut self, r: usize, rng: &mut ChaCha8Rng) -> u64;
    /// The total cost paid so far.
    fn cost(&self) -> u64;
}

/// Which online algorithm, by name (the binding's and the bench's spelling).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// [`RandomizedLine`] with its default base case.
    Randomized,
    /// [`DoubleCoverage`] (lazy).
    Deterministic,
}

impl Algorithm {
    pub fn parse(s: &str) -> Option<Algorithm> {
        match s {
            "randomized" | "randomized-line" => Some(Algorithm::Randomized),
            "deterministic" | "double-coverage" => Some(Algorithm::Deterministic),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Randomized => "randomized",
            Algorithm::Deterministic => "deterministic",
        }
    }
    /// A fresh instance on `n` points with the hole at `hole`.
    pub fn build(self, n: usize, hole: usize) -> Box<dyn HoleServer> {
        match self {
            Algorithm::Randomized => Box::new(RandomizedLine::new(n, hole)),
            Algorithm::Deterministic => Box::new(DoubleCoverage::new(n, hole)),
        }
    }
}

/// Serve every request in turn; the total cost.
pub fn run_sequence(alg: &mut dyn HoleServer, requests: &[usize], rng: &mut ChaCha8Rng) -> u64 {
    for &r in requests {
        alg.serve(r, rng);
    }
    alg.cost()
}

/// The result of one online algorithm on one sequence against the offline optimum from the same
/// start.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    pub online: u64,
    pub offline: u64,
    /// online / offline; online / 1 when the offline cost is 0 (then online is 0 too for a lazy
    /// algorithm that is never hit, and the ratio is reported as 1).
    pub ratio: f64,
}

/// Run `alg` (fresh, hole at `start`) on `requests` and compare with the exact offline optimum
/// from `start`.
pub fn measure(alg: Algorithm, n: usize, start: usize, requests: &[usize], rng: &mut ChaCha8Rng) -> Measured {
    let mut a = alg.build(n, start);
    let online = run_sequence(a.as_mut(), requests, rng);
    let offline = offline_cost(n, start, requests);
    let ratio = if offline == 0 { if online == 0 { 1.0 } else { online as f64 } } else { online as f64 / offline as f64 };
    Measured { online, offline, ratio }
}

/// The largest line the binding and the CLI accept (a work function is n words).
pub const MAX_POINTS: usize = 1 << 26;

/// Check a line, a start and requests before any algorithm runs (the algorithms assert them):
/// one line naming what is wrong.
pub fn check(n: usize, start: usize, requests: &[usize]) -> crate::Result<()> {
    use crate::Error::Config;
    if !(2..=MAX_POINTS).contains(&n) {
        return Err(Config(format!("kserver: n = {n} points; need 2 ≤ n ≤ {MAX_POINTS}")));
    }
    if start >= n {
        return Err(Config(format!("kserver: start {start} is not a point of 0..{n}")));
    }
    if let Some(i) = requests.iter().position(|&r| r >= n) {
        return Err(Config(format!("kserver: requests[{i}] = {} is not a point of 0..{n}", requests[i])));
    }
    Ok(())
}
