//! # tetrapair
//!
//! Exact verification of the kinematics of the equilateral tetrahedral
//! mechanism (two regular tetrahedral wire frames whose six paired edges stay
//! coplanar; Tarnai & Makai; Zsombor-Murray & Hyder, 1992).
//!
//! Modules in reading order: [`error`], [`field`] (Q on two bignum
//! backends, number fields with a real embedding), [`poly`] (sparse
//! multivariate polynomials), [`matrix`] (exact linear algebra), [`mechanism`] (frames,
//! derived constraints, rotations, Chen's closed forms), [`proof`] (claims,
//! obligations, verdicts, proof families), [`report`] (verdict table, JSON),
//! [`cli`] (the command-line front ends).
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Ring objects construct their elements (`QMal.from_i64(3)`): the
// ring-object style of the design takes `&self` in `from_*` on purpose.
#![allow(clippy::wrong_self_convention)]

pub mod cli;
pub mod error;
pub mod field;
pub mod matrix;
pub mod mechanism;
pub mod poly;
pub mod proof;
pub mod report;
pub mod rng;

pub use error::{Error, Result};
