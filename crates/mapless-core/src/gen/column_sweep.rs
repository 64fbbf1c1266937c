//! The scene family `column-sweep`: column scenes built to be hard for `randomized-wall` (§8).
//!
//! How it is built, against Randomized-Line as the robot runs it on the first window (W = n,
//! N = round(n) points, one per unit range of y in [−n/2, n/2], Step 1's m =
//! ⌈N/2^√(log N log log N)⌉; the algorithm is public, only its coins are not, so this is an
//! oblivious adversary, §8): at each even x one rectangle [x, x + 1] × [b, b + H], a *block* of
//! H = `block`·m ranges, and the block jumps `speed`·m ranges per column, sweeping the window
//! from end to end and back (start and direction seeded). Whenever the block covers the
//! robot's recursion region (I_{j−1} ∪ I_j ∪ I_{j+1}, 3m points) the requests of that column
//! raise C on I_j past m/2 and Randomized-Line moves to a random unmarked interval, which is free
//! space with probability about 1 − `block`/K (K = N/m intervals), so the robot walks there
//! (about a third of the window on average). The offline server only hops over the block, H per
//! sweep. Each sweep also marks every interval, so Step 5 resets and the pattern repeats.
//! A deterministic robot that steps just ahead of the block pays about what the offline does.

use super::place::{build, Placer};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::kserver::interval_size;
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    FamilyInfo {
        name: "column-sweep",
        summary: "a block of 5m ranges jumping m per column across the window: built against Randomized-Line (§8)",
        params: vec![
            ParamSpec::float("block", 5.0, Some(1.0), Some(1e6), "the block's height, in Randomized-Line intervals m"),
            ParamSpec::float("speed", 1.0, Some(0.0), Some(1e6), "how far the block jumps per column, in intervals m"),
        ],
        generate,
    }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let pts = (n.round() as i64).max(2);
    let m = interval_size(pts as usize) as i64;
    let lo = -(pts / 2);
    let hi = lo + pts;
    let h = ((p.f64("block") * m as f64).round() as i64).clamp(1, pts);
    let v = (p.f64("speed") * m as f64).round() as i64;
    let mut b = rng.gen_range(lo..=hi - h);
    let mut up = rng.gen_bool(0.5);
    let mut pl = Placer::for_n(n, vec![p2(0.0, 0.0)]);
    let mut x = 2.0;
    while x + 1.0 < n && !pl.exceeded() {
        pl.try_push(Aabb::new(p2(x, b as f64), p2(x + 1.0, (b + h) as f64)), 0.0);
        // v steps of one range, turning at the ends, in closed form: unfold the bounce onto a
        // circle of 2L positions (L = the block's free play).
        let l = hi - h - lo;
        if l > 0 {
            let u = b - lo;
            let t = if up && u < l || u == 0 { u } else { 2 * l - u };
            let t2 = (t + v) % (2 * l);
            (b, up) = if t2 == 0 { (lo, false) } else if t2 <= l { (lo + t2, true) } else { (lo + 2 * l - t2, false) };
        }
        x += 2.0;
    }
    build(name, p2(0.0, 0.0), Target::Wall { point: vec![n, 0.0], normal: vec![1.0, 0.0] }, None, &pl)
}
