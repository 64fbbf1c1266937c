//! The k-server module (§8, appendix): the offline C(i) recurrence against brute force, double
//! coverage's bounds, and Randomized-Line's invariants step by step.

use mapless_core::kserver::randomized_line::Level;
use mapless_core::kserver::requests::{against_double_coverage, corridor, merge_open, passable_in, uniform, Window};
use mapless_core::kserver::{interval_size, offline_cost, DoubleCoverage, HoleServer, RandomizedLine, WorkFunction};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::{BTreeMap, BinaryHeap};
use std::cmp::Reverse;

/// Brute force 1: a dynamic program over hole positions, each step any move (cost |a − b|),
/// never ending a step on the request. `start` None: free start.
fn dp_hole(n: usize, start: Option<usize>, req: &[usize]) -> u64 {
    let inf = u64::MAX / 4;
    let mut d: Vec<u64> = (0..n).map(|i| start.map_or(0, |s| i.abs_diff(s) as u64)).collect();
    for &r in req {
        let nd: Vec<u64> = (0..n)
            .map(|b| if b == r { inf } else { (0..n).map(|a| d[a] + a.abs_diff(b) as u64).min().unwrap() })
            .collect();
        d = nd;
    }
    *d.iter().min().unwrap()
}

/// Brute force 2: the k-server problem itself, n − 1 servers as a multiset (coinciding servers
/// allowed), Dijkstra over configurations with unit moves of one server; a request needs a server
/// on its point.
fn dijkstra_servers(n: usize, start_hole: usize, req: &[usize]) -> u64 {
    type Conf = Vec<u8>; // count of servers per point
    let start: Conf = (0..n).map(|i| u8::from(i != start_hole)).collect();
    let mut frontier: BTreeMap<Conf, u64> = [(start, 0)].into();
    for &r in req {
        // Dijkstra from all frontier configurations at once, to those with a server on r.
        let mut dist: BTreeMap<Conf, u64> = BTreeMap::new();
        let mut pq = BinaryHeap::new();
        for (c, &d) in &frontier {
            dist.insert(c.clone(), d);
            pq.push(Reverse((d, c.clone())));
        }
        while let Some(Reverse((d, c))) = pq.pop() {
            if dist.get(&c) != Some(&d) {
                continue;
            }
            for i in 0..n {
                if c[i] == 0 {
                    continue;
                }
                for j in [i.wrapping_sub(1), i + 1] {
                    if j >= n {
                        continue;
                    }
                    let mut e = c.clone();
                    e[i] -= 1;
                    e[j] += 1;
                    if dist.get(&e).is_none_or(|&x| x > d + 1) {
                        dist.insert(e.clone(), d + 1);
                        pq.push(Reverse((d + 1, e)));
                    }
                }
            }
        }
        frontier = dist.into_iter().filter(|(c, _)| c[r] > 0).collect();
    }
    *frontier.values().min().unwrap()
}

#[test]
fn offline_recurrence_equals_both_brute_forces_on_small_lines() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let mut cases = 0;
    for n in 2..=8usize {
        for _ in 0..60 {
            let len = rng.gen_range(0..=14);
            let req = uniform(n, len, &mut rng);
            let s = rng.gen_range(0..n);
            let c = offline_cost(n, s, &req);
            assert_eq!(c, dp_hole(n, Some(s), &req), "n {n} start {s} {req:?}");
            let mut w = WorkFunction::free_start(n);
            req.iter().for_each(|&r| {
                w.request(r);
            });
            assert_eq!(w.min(), dp_hole(n, None, &req), "free start, n {n} {req:?}");
            if n <= 5 && len <= 9 {
                assert_eq!(c, dijkstra_servers(n, s, &req), "k-server brute force, n {n} start {s} {req:?}");
            }
            cases += 1;
        }
    }
    assert_eq!(cases, 7 * 60);
}

#[test]
fn work_function_is_per_point_exact_and_monotone() {
    // C(i) itself (not only its minimum) against the dynamic program ending at i.
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for n in 2..=7usize {
        for _ in 0..40 {
            let req = uniform(n, rng.gen_range(1..12), &mut rng);
            let s = rng.gen_range(0..n);
            let mut w = WorkFunction::fixed_start(n, s);
            let mut prev = w.values().to_vec();
            for (t, &r) in req.iter().enumerate() {
                w.request(r);
                assert!(w.values().iter().zip(&prev).all(|(a, b)| a >= b), "C decreased");
                assert!(w.values().windows(2).all(|p| p[0].abs_diff(p[1]) <= 1), "C not 1-Lipschitz");
                prev = w.values().to_vec();
                for i in 0..n {
                    // the least cost ending at i: run the DP on req[..=t] then force the end at i
                    let inf = u64::MAX / 4;
                    let mut d: Vec<u64> = (0..n).map(|a| a.abs_diff(s) as u64).collect();
                    // serve q from any point but q, then the hole may move anywhere (back onto q too)
                    for &q in &req[..=t] {
                        let served: Vec<u64> = (0..n).map(|a| if a == q { inf } else { d[a] }).collect();
                        d = (0..n).map(|b| (0..n).map(|a| served[a] + a.abs_diff(b) as u64).min().unwrap()).collect();
                    }
                    assert_eq!(w.get(i), d[i], "C({i}) after {:?}", &req[..=t]);
                }
            }
        }
    }
}

#[test]
fn double_coverage_is_lazy_and_within_its_competitive_bound() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for n in [2usize, 3, 5, 8, 17, 40] {
        for trial in 0..10 {
            let s = rng.gen_range(0..n);
            let req = if trial % 2 == 0 { uniform(n, 300, &mut rng) } else { against_double_coverage(n, s, 300) };
            let mut dc = DoubleCoverage::new(n, s);
            let mut h = s;
            for &r in &req {
                let c = dc.serve(r, &mut rng);
                assert_ne!(dc.hole(), r, "hole left on the request");
                if r != h {
                    assert_eq!(c, 0, "lazy: a request off the hole moves nothing");
                    assert_eq!(dc.hole(), h);
                } else {
                    assert_eq!(c, dc.hole().abs_diff(h) as u64);
                }
                h = dc.hole();
            }
            assert!(dc.cost() <= dc.virtual_cost(), "lazy {} > virtual {}", dc.cost(), dc.virtual_cost());
            // DC: cost ≤ k·OPT + Φ0 with Φ0 = Σ_{i<j} d(s_i, s_j) (k·M = 0 at the common start).
            let k = (n - 1) as u64;
            let pos: Vec<u64> = (0..n as u64).filter(|&p| p != s as u64).collect();
            let phi0: u64 = pos.iter().enumerate().map(|(i, a)| pos[i + 1..].iter().map(|b| b - a).sum::<u64>()).sum();
            let opt = offline_cost(n, s, &req);
            assert!(dc.virtual_cost() <= k * opt + phi0, "DC {} > k·OPT + Φ0 = {}", dc.virtual_cost(), k * opt + phi0);
        }
    }
}

#[test]
fn the_adversary_hits_double_coverage_every_time() {
    let (n, s) = (64, 32);
    let req = against_double_coverage(n, s, 500);
    let mut dc = DoubleCoverage::new(n, s);
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    for &r in &req {
        assert_eq!(dc.hole(), r);
        assert!(dc.serve(r, &mut rng) >= 1);
    }
}

fn check_levels(rl: &RandomizedLine, n: usize) {
    let lv: &[Level] = rl.levels();
    let mut region = (0usize, n);
    for l in lv {
        assert_eq!((l.lo, l.len), region, "a level's region is its parent's I_{{j-1}} ∪ I_j ∪ I_{{j+1}}");
        assert_eq!(l.m, interval_size(l.len));
        assert!(l.len >= 16);
        for t in 0..l.intervals() {
            let iv = l.interval(t);
            let mn = l.c[iv.start - l.lo..iv.end - l.lo].iter().copied().min().unwrap();
            assert_eq!(l.imin[t], mn, "interval minimum out of date");
            if l.marked[t] {
                assert!(2 * mn >= l.m as u64, "marked interval with min C {mn} < m/2 = {}/2", l.m);
            }
        }
        assert!(!l.marked[l.chosen], "the chosen interval is marked");
        assert!(2 * l.imin[l.chosen] <= l.m as u64, "Step 3 should have ended");
        assert!(l.region(l.chosen).contains(&rl.hole()));
        assert!(l.c.windows(2).all(|p| p[0].abs_diff(p[1]) <= 1));
        let r = l.region(l.chosen);
        region = (r.start, r.end - r.start);
    }
    if n >= 16 && !lv.is_empty() {
        assert_eq!(rl.base_region(), region, "the base case runs on the innermost region");
    }
    let (blo, blen) = rl.base_region();
    assert!(rl.hole() >= blo && rl.hole() < blo + blen);
}

fn invariants_on(n: usize, req: &[usize], seed: u64) -> u64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut rl = RandomizedLine::new(n, n / 2);
    // Level 0 is never rebuilt: its C must equal the free-start work function over the requests
    // since its last Step 2.
    let mut w0 = WorkFunction::free_start(n);
    // level 0 is built at the first request, with resets = 1, and its C counts that request
    let mut resets0 = 1;
    let mut prev: BTreeMap<u64, (u64, Vec<u64>)> = BTreeMap::new();
    let mut moved = 0u64;
    for &r in req {
        let h = rl.hole();
        let c = rl.serve(r, &mut rng);
        assert_ne!(rl.hole(), r, "the hole is on the request after service");
        assert!(c >= rl.hole().abs_diff(h) as u64);
        moved += c;
        if let Some(l0) = rl.levels().first() {
            if l0.resets != resets0 {
                w0 = WorkFunction::free_start(n);
                resets0 = l0.resets;
                // a reset happens after this request's update, so w0 is all zeros like l0.c
            } else {
                w0.request(r);
            }
            assert_eq!(l0.c, w0.values(), "level 0's C is not the work function since its Step 2");
        }
        for l in rl.levels() {
            if let Some((res, old)) = prev.get(&l.id) {
                if *res == l.resets {
                    assert!(l.c.iter().zip(old).all(|(a, b)| a >= b), "C decreased without a Step 2");
                }
            }
        }
        prev = rl.levels().iter().map(|l| (l.id, (l.resets, l.c.clone()))).collect();
        check_levels(&rl, n);
    }
    assert_eq!(moved, rl.cost());
    rl.cost()
}

#[test]
fn randomized_line_invariants_on_random_adversarial_and_corridor_sequences() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut steps_by_level = [0u64; 4];
    for (i, n) in [16usize, 40, 100, 300, 1000].into_iter().enumerate() {
        let seqs = vec![
            uniform(n, 4000, &mut rng),
            against_double_coverage(n, n / 2, 4000),
            corridor(n, 3000 / n.max(1) + 4, interval_size(n).max(2), n / 3),
            // hammer one spot: the hole is pushed out, Step 3 must end and mark
            (0..4000).map(|t| (n / 2 + t % 5) % n).collect(),
        ];
        for (k, s) in seqs.iter().enumerate() {
            invariants_on(n, s, 100 + (i * 10 + k) as u64);
        }
        let mut rl = RandomizedLine::new(n, n / 2);
        let mut r2 = ChaCha8Rng::seed_from_u64(5);
        for &r in &seqs[1] {
            rl.serve(r, &mut r2);
        }
        steps_by_level[rl.levels().len().min(3)] += 1;
    }
    // The recursion really recurses at these n (n = 300, 1000: two levels).
    assert!(steps_by_level[2] + steps_by_level[3] >= 1, "{steps_by_level:?}");
}

#[test]
fn randomized_line_marks_and_restarts() {
    // Requests that sweep the whole line push every interval's C up: Step 4 marks, Step 5
    // re-initializes (resets grows), and Step 3 chooses repeatedly.
    let n = 200;
    let m = interval_size(n) as u64;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut rl = RandomizedLine::new(n, 100);
    // Sweeps of the lower half only: its intervals are marked (C ≥ m/2), the upper half's never
    // (C stays 0), and the hole ends in an unmarked upper interval.
    // (seed 1: the first Step 3 choice is in the lower half, so a Step 4 happens there)
    rl.serve(0, &mut rng);
    assert!(rl.levels()[0].interval(rl.levels()[0].chosen).end <= n / 2);
    for round in 0..3 * m {
        for r in 0..n / 2 {
            rl.serve(if round % 2 == 0 { r } else { n / 2 - 1 - r }, &mut rng);
        }
    }
    let l0 = &rl.levels()[0];
    let k = l0.intervals();
    assert_eq!(l0.resets, 1);
    for t in 0..k {
        let iv = l0.interval(t);
        if iv.end <= n / 2 - (m as usize) {
            assert!(l0.marked[t], "lower interval {t} unmarked");
        }
        if iv.start >= n / 2 {
            assert!(!l0.marked[t], "upper interval {t} marked with C = 0");
        }
    }
    assert!(l0.marked.iter().filter(|&&b| b).count() >= k / 2 - 2, "{:?}", l0.marked);
    assert!(l0.interval(l0.chosen).start >= n / 2 - m as usize);
    assert!(rl.hole() >= n / 2 - 3 * m as usize);
    // Full sweeps raise every C together: all marked at once, Step 5 again and again.
    for round in 0..40 * m {
        for r in 0..n {
            rl.serve(if round % 2 == 0 { r } else { n - 1 - r }, &mut rng);
        }
    }
    let l0 = &rl.levels()[0];
    assert!(l0.resets >= 10, "no Step 5 restarts: resets = {}", l0.resets);
    assert!(l0.choices >= l0.resets);
}

#[test]
fn randomized_line_is_reproducible_from_its_seed_and_small_lines_are_double_coverage() {
    let mut g = ChaCha8Rng::seed_from_u64(2);
    let req = uniform(500, 3000, &mut g);
    let run = |seed| {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut rl = RandomizedLine::new(500, 250);
        req.iter().map(|&r| rl.serve(r, &mut rng)).collect::<Vec<_>>()
    };
    assert_eq!(run(9), run(9));
    assert_ne!(run(9), run(10), "the coins change nothing?");
    for n in 2..16 {
        let req = uniform(n, 300, &mut g);
        let mut a = RandomizedLine::new(n, n / 2);
        let mut b = DoubleCoverage::new(n, n / 2);
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        for &r in &req {
            assert_eq!(a.serve(r, &mut rng), b.serve(r, &mut rng));
        }
    }
}

#[test]
fn window_ranges_blocking_and_passing() {
    let w = Window::centred(0.0, 8.0, 8); // ranges [-4,-3], ..., [3,4]
    assert_eq!(w.range(0), (-4.0, -3.0));
    assert_eq!(w.point_of(-4.0), 0);
    assert_eq!(w.point_of(-3.0), 0, "a shared end belongs to the lower range");
    assert_eq!(w.point_of(-2.5), 1);
    assert_eq!(w.point_of(100.0), 7);
    // (−3, 1) blocks [−3,−2], [−2,−1], [−1,0]? no: a < lo needs −3 < −3 for range 1. Ranges 2, 3.
    let m = merge_open(vec![(-3.0, 1.0)]);
    assert_eq!(w.blocked(&m), vec![2, 3]);
    // touching intervals stay apart: y = 0 passes between (−3, 0) and (0, 2)
    let m = merge_open(vec![(0.0, 2.0), (-3.0, 0.0)]);
    assert_eq!(m, vec![(-3.0, 0.0), (0.0, 2.0)]);
    assert_eq!(w.blocked(&m), vec![2], "[-1,0] and [0,1] pass at 0, [1,2] at 2");
    assert_eq!(passable_in(&m, -1.0, 0.0, -0.7), Some(0.0));
    assert_eq!(passable_in(&m, -1.0, 0.0, 5.0), Some(0.0));
    // overlapping ones merge
    assert_eq!(merge_open(vec![(0.0, 2.0), (1.0, 5.0), (-1.0, 0.5)]), vec![(-1.0, 5.0)]);
    assert_eq!(passable_in(&[(-10.0, 10.0)], -1.0, 1.0, 0.0), None);
    assert_eq!(passable_in(&[(-10.0, 0.5)], -1.0, 1.0, 0.0), Some(0.5));
}
