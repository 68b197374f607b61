"""Write the reference reduced Groebner bases of data/groebner/*.txt.

Run with SymPy installed:  python3 data/groebner/make_reference.py
Each basis is printed in tetrapair's canonical text (terms descending in the
order, `-3/2*x0^2*x1`), one polynomial a line, sorted by leading monomial
descending (tetrapair's convention), after a header naming what produced it.
"""
import os
import sympy
from sympy import groebner, symbols, Poly, Rational

HERE = os.path.dirname(os.path.abspath(__file__))


def cyclic(n):
    xs = symbols(" ".join(f"x{i}" for i in range(n)))
    eqs = []
    for d in range(1, n):
        eqs.append(sum(sympy.Mul(*[xs[(i + k) % n] for k in range(d)]) for i in range(n)))
    eqs.append(sympy.Mul(*xs) - 1)
    return xs, eqs


def katsura(n):
    us = symbols(" ".join(f"u{i}" for i in range(n + 1)))

    def u(m):
        m = abs(m)
        return us[m] if m <= n else 0

    eqs = []
    for m in range(n):
        eqs.append(sum(u(l) * u(m - l) for l in range(-n, n + 1)) - u(m))
    eqs.append(u(0) + 2 * sum(u(l) for l in range(1, n + 1)) - 1)
    return us, [sympy.expand(e) for e in eqs]


def term_text(xs, monom, coeff):
    vs = []
    for x, e in zip(xs, monom):
        if e == 1:
            vs.append(str(x))
        elif e > 1:
            vs.append(f"{x}^{e}")
    c = Rational(coeff)
    cs = str(c)
    if not vs:
        return cs
    v = "*".join(vs)
    if c == 1:
        return v
    if c == -1:
        return "-" + v
    return f"{cs}*{v}"


def poly_text(xs, p, order):
    parts = [term_text(xs, m, c) for m, c in Poly(p, *xs).terms(order=order)]
    out = parts[0]
    for t in parts[1:]:
        out += " - " + t[1:] if t.startswith("-") else " + " + t
    return out


def write(name, xs, eqs, order, descr):
    g = groebner(eqs, *xs, order=order)
    # SymPy returns the reduced basis; sort by leading monomial descending.
    polys = list(g.exprs)
    # SymPy clears denominators; tetrapair's reduced bases are monic.
    polys = [sympy.expand(p / Poly(p, *xs).terms(order=order)[0][1]) for p in polys]
    key = lambda p: sympy.polys.orderings.monomial_key(order)(Poly(p, *xs).monoms(order=order)[0])
    polys.sort(key=key, reverse=True)
    path = os.path.join(HERE, f"{name}_{order}.txt")
    with open(path, "w") as f:
        f.write(f"# {descr}\n")
        f.write(f"# Produced by SymPy {sympy.__version__} groebner(F, {', '.join(map(str, xs))}, order='{order}')\n")
        f.write("# (reduced basis over Q; SymPy clears denominators, so each element was then divided by its leading\n")
        f.write("# coefficient), printed in tetrapair canonical text by data/groebner/make_reference.py;\n")
        f.write("# one polynomial a line, sorted by leading monomial descending.\n")
        for p in polys:
            f.write(poly_text(xs, p, order) + "\n")


if __name__ == "__main__":
    xs, eqs = cyclic(4)
    write("cyclic4", xs, eqs, "grevlex", "cyclic-4: the elementary cyclic sums of x0..x3 of degrees 1..3, and x0*x1*x2*x3 - 1")
    write("cyclic4", xs, eqs, "lex", "cyclic-4: the elementary cyclic sums of x0..x3 of degrees 1..3, and x0*x1*x2*x3 - 1")
    xs, eqs = cyclic(5)
    write("cyclic5", xs, eqs, "grevlex", "cyclic-5: the cyclic sums of x0..x4 of degrees 1..4, and x0*x1*x2*x3*x4 - 1")
    us, eqs = katsura(4)
    d = "katsura-4: sum_{l=-4..4} u_l u_{m-l} - u_m (m = 0..3) and u0 + 2(u1+..+u4) - 1, with u_{-l} = u_l"
    write("katsura4", us, eqs, "grevlex", d)
    write("katsura4", us, eqs, "lex", d)
