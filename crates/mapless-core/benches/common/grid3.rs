//! The random cuboid grid shared by the 3-D benchmarks (benches/world3.rs, benches/optimum3.rs):
//! N axis-parallel cuboids, one per cell of a jittered ∛N × ∛N × ∛N grid of cells 4 wide, sides 1 to 3.
use mapless_core::{Obstacle, Shape};

pub struct Rng(pub u64);
impl Rng {
    pub fn f(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The cuboids, the grid's side length and its cells per axis k.
pub fn grid_cuboids(n: usize, seed: u64) -> (Vec<Obstacle>, f64, usize) {
    let k = (n as f64).cbrt().ceil() as usize;
    let mut rng = Rng(seed);
    let mut obs = Vec::with_capacity(n);
    for i in 0..n {
        let c = [(i % k) as f64 * 4.0, ((i / k) % k) as f64 * 4.0, (i / (k * k)) as f64 * 4.0];
        let mut min = [0.0; 3];
        let mut max = [0.0; 3];
        for a in 0..3 {
            let w = 1.0 + 2.0 * rng.f();
            min[a] = c[a] + rng.f() * (4.0 - w);
            max[a] = min[a] + w;
        }
        obs.push(Obstacle::new(Shape::Box { min, max }));
    }
    (obs, k as f64 * 4.0, k)
}
