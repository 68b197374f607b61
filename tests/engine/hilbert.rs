//! Hilbert series of monomial ideals (the dimension and degree of a
//! projective variety from the leading monomials of its Gröbner basis):
//! known answers.

use tetrapair::poly::groebner::hilbert::HilbertSeries;

/// Known answers: the whole ring of P³ (dimension 3, degree 1), a twisted
/// cubic's initial ideal (x0x2, x0x3, x1x3 in grevlex: a curve of degree 3,
/// Hilbert polynomial 3s + 1), a complete intersection of a quadric and a
/// cubic (degree 6, 6s − 3), a point, and the unit ideal.
#[test]
fn known_series() {
    let p3 = HilbertSeries::of_monomials(4, &[]).unwrap();
    assert_eq!((p3.projective_dimension(), p3.degree()), (Some(3), Some(1)));
    let cubic = HilbertSeries::of_monomials(4, &[vec![1, 0, 1, 0], vec![1, 0, 0, 1], vec![0, 1, 0, 1]]).unwrap();
    assert_eq!((cubic.projective_dimension(), cubic.degree()), (Some(1), Some(3)));
    assert_eq!(cubic.polynomial_text().unwrap(), "3s + 1");
    let ci = HilbertSeries::of_monomials(4, &[vec![2, 0, 0, 0], vec![0, 3, 0, 0]]).unwrap();
    assert_eq!((ci.projective_dimension(), ci.degree()), (Some(1), Some(6)));
    assert_eq!(ci.polynomial_text().unwrap(), "6s − 3");
    let point = HilbertSeries::of_monomials(3, &[vec![1, 0, 0], vec![0, 1, 0]]).unwrap();
    assert_eq!((point.projective_dimension(), point.degree()), (Some(0), Some(1)));
    assert_eq!(point.polynomial_text().unwrap(), "1");
    let unit = HilbertSeries::of_monomials(3, &[vec![0, 0, 0]]).unwrap();
    assert!(unit.numerator().is_empty() && unit.degree().is_none() && unit.is_valid());
    // HF agrees with the polynomial in large degree: the twisted cubic
    // has 3s + 1 standard monomials of degree s.
    assert_eq!(cubic.polynomial_at(10), Some(31));
    for s in [&p3, &cubic, &ci, &point] {
        assert!(s.is_valid());
    }
}
