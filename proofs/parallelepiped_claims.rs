//! Proof binary `parallelepiped-claims`: the parallelepiped claims P01–P06
//! of `data/PARALLELEPIPED_CLAIMS.md` (issue #23 item 4), decided by the
//! family `parallelepiped`. They are not among the 22 claims of `tetrapair
//! verify`. Exit 0 when every obligation checked (open claims included), 1
//! when one failed, 2 on a bad argument or an internal error.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(tetrapair::proof::families::parallelepiped::main_with_args(&args));
}
