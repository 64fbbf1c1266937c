//! The scene family `room-comb` (what it is for: its `summary` in [`info`]).

use super::place::{build, Placer, rect};
use super::FamilyInfo;
use crate::error::Result;
use crate::geom::{p2, Aabb};
use crate::params::{ParamSpec, Params};
use crate::scene::{Scene, Target};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

pub fn info() -> FamilyInfo {
    let params = vec![
        ParamSpec::float("height", 1.2, Some(0.1), Some(2.0), "bar height as a multiple of n"),
        ParamSpec::float(
            "spread",
            0.0,
            Some(0.0),
            Some(1.0),
            "bar bottoms uniform in [0.5, 1.5 + spread·n] (0: all within 1 of the floor, the worst case; 0.8: bottoms spread over the room)",
        ),
    ];
    FamilyInfo { name: "room-comb", summary: "a room crossed by tall vertical bars 1 wide, 2 apart, all reaching past y = n, bottoms near the floor: \
                  every iteration of Oriented-Room-Find gains only m + O(1) and costs Θ(n) (§3's worst case)", params, generate }
}

fn generate(n: f64, p: &Params, rng: &mut ChaCha8Rng, name: String) -> Result<Scene> {
    let b = Aabb::new(p2(0.0, 0.0), p2(2.0 * n, 2.0 * n));
    let (s, t) = (p2(0.0, 0.0), p2(n, n));
    let hgt = p.f64("height") * n;
    let mut pl = Placer::for_n(n, vec![s, t]);
    let mut x = 1.0;
    while x + 1.0 <= 2.0 * n - 0.5 && !pl.exceeded() {
        // Bottoms near the floor (spread 0): Step 3's greedy ⟨+x,−y⟩ path runs down
        // the bar at x̂ and under all the others, so y0 stays ≈ 1, each Step 2 climbs
        // ≈ n and gains only the next bar past t̃, and Step 1 pays ≈ 2m per bar.
        let lo = rng.gen_range(0.5..1.5 + p.f64("spread") * n);
        let hi = (lo + hgt).min(2.0 * n - 0.5);
        if hi - lo >= 1.0 {
            pl.try_push(rect(x, lo, x + 1.0, hi), 0.25);
        }
        x += 2.0;
    }
    build(name, s, Target::Point(vec![t.x, t.y]), Some(b), &pl)
}
