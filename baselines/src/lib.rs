//! `baselines`: every retargeting method the harness compares, behind one [`Retargeter`]
//! trait ([`retargeter`]), and the building blocks they share ([`human_map`]: hand frames
//! from keypoints, the human-to-robot arm mapping; [`solver`]: the bounded dense and banded
//! trajectory Levenberg–Marquardt; [`chain`]: partial kinematics for solvers; [`vector_hand`]:
//! vector-based hand retargeting; [`segment`], [`registration`], [`se3_fit`], [`diff_ik`],
//! [`timeline`], [`priority_ik`]: the OKAMI/ORION building blocks). Methods so far: [`direct`] (the paper's
//! Fig. 1(a)(b) conventional pipeline, the floor), [`okami`] (OKAMI-style) and [`orion`]
//! (ORION-style), [`objretarget`] (the paper's method, with its ablation switches).
pub mod chain;
pub mod diff_ik;
pub mod direct;
pub mod human_map;
pub mod objretarget;
pub mod okami;
pub mod orion;
pub mod priority_ik;
pub mod registration;
pub mod registry;
pub mod retargeter;
pub mod se3_fit;
pub mod segment;
pub mod solver;
pub mod timeline;
pub mod vector_hand;

pub use registry::{all, by_id, configured, ids};
pub use retargeter::{MethodError, MethodInput, MethodOutput, Reference, Retargeter, Switch};
pub use tasks;
