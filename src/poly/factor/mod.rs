//! Factorisation of polynomials over Q.
