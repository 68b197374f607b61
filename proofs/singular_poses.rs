//! Proof binary `singular-poses`: claims C13–C17 and C19 (the exact
//! catalog of singular poses: BP, CBP, CP, TV, TF, RBP). Exit 0 only when
//! every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("singular-poses"));
}
