//! Proof binary `rotational-manifold`: claim C03 (which rotations admit a
//! translation), by the exact rank-stratified case analysis of the linear
//! model. Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("rotational-manifold"));
}
