//! Proof binary `constraints`: claims C01, C02 (the derived constraint
//! system against the printed Eqs. (1a)–(1f), and BP). Exit 0 only when
//! every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("constraints"));
}
