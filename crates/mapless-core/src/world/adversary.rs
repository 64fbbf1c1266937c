//! The hook through which an online adversary builds the scene while the robot moves. It lives
//! beside the world, not in `adversary/` (the adversaries themselves and their registry) or in
//! `motion` (the robot's vocabulary): the world calls it before every straight motion and it
//! writes the world's truth (the [`SolidSet`]), so it depends on the free space and the scene,
//! never on the robot's motions.

use crate::geom::P2;
use crate::scene::Obstacle;
use crate::space::SolidSet;

/// Something that builds the scene while the robot moves (the lower-bound adversaries). It is
/// asked before every straight piece of motion and may commit obstacles that the robot has not
/// sensed yet; it must never contradict what the robot already knows.
pub trait Adversary {
    fn before_motion(&mut self, from: P2, to: P2, set: &mut SolidSet, committed: &mut Vec<Obstacle>);
}
