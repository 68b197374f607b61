//! Proof binary `mobility`: claim C20 (the three-degree-of-freedom region
//! where two planes of the rotational manifold meet), by the exact rank of
//! the twist Jacobian. Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("mobility"));
}
