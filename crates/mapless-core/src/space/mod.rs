//! The free space, once: the rules that decide where a robot or a path may go, shared by the
//! world (which executes motions and looks) and the offline optimum (which searches paths).
//!
//! - [`solid`]: the one solid type ([`Solid`], kinds polygon, segment, outside of the bounds),
//!   the query traits every shape implements (motion entry, local boundary, containment,
//!   occlusion), and the set of solids with its spatial index ([`SolidSet`]).
//! - `polygon.rs`, `segment.rs`, `outside.rs`: one file per shape.
//! - [`local`]: the boundary at a point (rays, wedges, sectors), the exact angular predicates,
//!   the sealed rule's arcs.
//! - [`occlusion`]: facing chains, radius pieces, the one hidden-interval set.
//! - `edge_grid`: the index of a large polygon's edges (a prefilter of the exact tests).
//! - `bvh`: the bounding-volume tree and the one best-first walk with a prune predicate.
//!
//! The independent oracles (the test validator in `tests/common`, the i128 and lattice brute
//! forces of the optimum) share no code with this module.

/// `heap_order!(T, |a, b| cmp)`: `Eq`, `PartialOrd` and `Ord` for a `BinaryHeap` entry from one
/// comparison (`a` pops first when `cmp` is `Greater`); the walks and piece queues use it.
macro_rules! heap_order {
    ($t:ty, |$a:ident, $b:ident| $cmp:expr) => {
        impl Eq for $t {}
        impl PartialOrd for $t {
            fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
                Some(self.cmp(o))
            }
        }
        impl Ord for $t {
            fn cmp(&self, o: &Self) -> std::cmp::Ordering {
                let ($a, $b) = (self, o);
                $cmp
            }
        }
    };
}
pub(crate) use heap_order;

pub(crate) mod bvh;
pub(crate) mod edge_grid;
pub mod local;
pub(crate) mod occlusion;
mod outside;
mod polygon;
mod segment;
pub mod solid;

pub use solid::{Feature, Solid, SolidKind, SolidSet};
