//! Proof binary `convexity`: claim C22 (the TF configuration: its exact
//! convex hull, convexity and face stability, and |b| extreme at TF).
//! Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("convexity"));
}
