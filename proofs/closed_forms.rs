//! Proof binary `closed-forms`: claims C04–C12 (Chen's closed-form motions
//! proved identically; the lost Eq. (13) derived; Eq. (18) per direction;
//! the motion properties). Exit 0 only when every obligation checked.

fn main() {
    std::process::exit(tetrapair::report::console::family_main("closed-forms"));
}
