//! Proof binary `limit`: claim C18 (the physical limit of the type I
//! continuum around BP, Eq. (5)). Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("limit"));
}
