//! `baselines`: every retargeting method the harness compares, behind one [`Retargeter`]
//! trait ([`retargeter`]), and the building blocks they share ([`human_map`]: hand frames
//! from keypoints, the human-to-robot arm mapping; [`solver`]: the bounded dense and banded
//! trajectory Levenberg–Marquardt; [`chain`]: partial kinematics for solvers; [`vector_hand`]:
//! vector-based hand retargeting). Methods so far: [`direct`] (the paper's
//! Fig. 1(a)(b) conventional pipeline, the floor) and [`objretarget`] (the paper's method,
//! with its ablation switches). OKAMI-style and ORION-style come with their issues.
pub mod chain;
pub mod direct;
pub mod human_map;
pub mod objretarget;
pub mod retargeter;
pub mod solver;
pub mod vector_hand;

pub use retargeter::{
    MethodError, MethodInput, MethodOutput, Reference, Retargeter, all, by_id, ids,
};
pub use tasks;
