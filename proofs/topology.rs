//! Proof binary `topology`: the graph of singular poses and the motions
//! between them, every edge checked exactly; the complete real motions;
//! claim C21 (actuation). Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("topology"));
}
