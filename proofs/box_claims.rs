//! Proof binary `box-claims`: the box claims B01–B04 of
//! `data/BOX_CLAIMS.md` (Makai and Tarnai, arXiv 1807.01548), decided by the
//! family `boxed` through `proof::decide`. They are not among the 22 claims
//! of `tetrapair verify`. Exit 0 when every obligation checked (open claims
//! included), 1 when one failed, 2 on a bad argument or an internal error.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(tetrapair::proof::families::boxed::main_with_args(&args));
}
