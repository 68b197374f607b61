//! Finding texts are computed: a text that states a value states the
//! value computed, so that a perturbed run cannot print the paper's words
//! (issue 24 §8: the C20 finding "it is 3 … it is 2" was a literal).

use tetrapair::proof::families::mobility;

fn c20_finding(input: &mobility::Input) -> String {
    let o = mobility::run_with(input).unwrap();
    o.claims.iter().find(|c| c.id() == "C20").expect("C20 is decided").finding().to_string()
}

#[test]
fn the_c20_finding_states_the_computed_mobilities() {
    let paper = c20_finding(&mobility::Input::paper());
    assert!(paper.contains("at BP and at CBP it is 3;") && paper.contains("along type 2 it is 2 —"), "{paper}");
    assert!(paper.contains("has no extent within the planes"), "{paper}");
    // Expecting 4 on the lines: the computed values stay 3 and 2, and the
    // conclusion is no longer the paper's.
    let bad = c20_finding(&mobility::Input { on_lines: 4, ..mobility::Input::paper() });
    assert!(bad.contains("it is 3;") && !bad.contains("has no extent"), "{bad}");
    assert!(bad.contains("not the mobilities expected (4 on the lines, 2 in the planes"), "{bad}");
}
