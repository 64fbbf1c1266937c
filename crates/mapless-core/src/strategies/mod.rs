//! The strategies, one file each, named for the paper's (or the baseline's) name.
//!
//! To add one: write `strategies/NAME.rs` with a type implementing
//! [`crate::strategy::Strategy`] and a `pub fn info() -> StrategyInfo`, then list it in
//! [`all`]. Shared building blocks (greedy paths, going round an obstacle, doubling walks) live
//! in [`kit`] and are written once.

pub mod kit;
pub mod bug2;
pub mod greedy;
pub mod point_to_point;
pub mod room_find;
pub mod wall_sweep;

use crate::strategy::StrategyInfo;

/// Every registered strategy, in a stable order.
pub fn all() -> Vec<StrategyInfo> {
    vec![greedy::info(), bug2::info(), wall_sweep::info(), room_find::info(), point_to_point::info()]
}
