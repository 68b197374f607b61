#!/usr/bin/env python3
"""Issue 13's benchmark table, measured in one run: each task in tetrapair
(its release examples) beside the same task in a reference system
(Singular for Groebner bases, FLINT through python-flint for the rest),
and the ratio tetrapair / reference.

Usage: benches/peers/run.sh [--repeat N] [--long]  (run.sh builds the
examples and calls this script with --bin). Every figure is the best of N
runs (N = --repeat, default 5) of the timed part alone, one thread; a
reference that is not installed is reported as missing, not guessed.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import flint
except ImportError:  # reported per task
    flint = None

SINGULAR = shutil.which("Singular")


def kv(line):
    """key=value pairs of an example's output line."""
    return dict(tok.split("=", 1) for tok in line.split() if "=" in tok)


def run(bin_dir, name, *args):
    out = subprocess.run([os.path.join(bin_dir, name), *map(str, args)], check=True, capture_output=True, text=True)
    return out.stdout


def best(f, n):
    t = float("inf")
    for _ in range(n):
        s = time.perf_counter()
        f()
        t = min(t, time.perf_counter() - s)
    return t


# --- systems -----------------------------------------------------------------


def cyclic(n):
    xs = [f"x{i}" for i in range(n)]
    gens = []
    for d in range(1, n):
        gens.append(" + ".join("*".join(xs[(i + j) % n] for j in range(d)) for i in range(n)))
    gens.append("*".join(xs) + " - 1")
    return xs, gens


def katsura(n):
    us = [f"u{i}" for i in range(n + 1)]

    def u(m):
        m = abs(m)
        return us[m] if m <= n else None

    gens = []
    for m in range(n):
        terms = [f"{u(l)}*{u(m - l)}" for l in range(-n, n + 1) if u(l) and u(m - l)]
        gens.append(" + ".join(terms) + f" - {us[m]}")
    gens.append(" + ".join([us[0]] + [f"2*{x}" for x in us[1:]]) + " - 1")
    return us, gens


def singular_std(vars_, gens, repeat):
    """Best wall time (s) of std over Q in dp with a reduced basis, and the
    basis size; None when Singular is missing."""
    if SINGULAR is None:
        return None
    script = f"""system("--ticks-per-sec", 1000000);
option(redSB);
ring r = 0, ({",".join(vars_)}), dp;
ideal i = {", ".join(gens)};
int best = 2147483647; int k; int t; ideal g;
for (k = 1; k <= {repeat}; k++) {{ t = rtimer; g = std(i); t = rtimer - t; if (t < best) {{ best = t; }} }}
print(best); print(size(g));
quit;
"""
    with tempfile.NamedTemporaryFile("w", suffix=".sing", delete=False) as f:
        f.write(script)
    try:
        out = subprocess.run([SINGULAR, "-q", f.name], check=True, capture_output=True, text=True).stdout.split()
    finally:
        os.unlink(f.name)
    return int(out[0]) / 1e6, int(out[1])


def singular_modstd(vars_, gens):
    """Wall time (s) of one modStd over Q in dp (modstd.lib: multimodular,
    its own verification), and the basis size; None when Singular is
    missing."""
    if SINGULAR is None:
        return None
    script = f"""system("--ticks-per-sec", 1000000);
LIB "modstd.lib";
ring r = 0, ({",".join(vars_)}), dp;
ideal i = {", ".join(gens)};
int t = rtimer; ideal g = modStd(i); t = rtimer - t;
print(t); print(size(g));
quit;
"""
    with tempfile.NamedTemporaryFile("w", suffix=".sing", delete=False) as f:
        f.write(script)
    try:
        out = subprocess.run([SINGULAR, "-q", f.name], check=True, capture_output=True, text=True).stdout.split()
    finally:
        os.unlink(f.name)
    return int(out[-2]) / 1e6, int(out[-1])


# --- tetrapair text to FLINT --------------------------------------------------

NUM = re.compile(r"(?<![\w^])(\d+)")


def to_flint(text, gens):
    """A polynomial in tetrapair's canonical text as an fmpq_mpoly."""
    expr = NUM.sub(r"Q(\1)", text).replace("^", "**")
    env = dict(gens)
    env["Q"] = flint.fmpq
    return eval(expr, {"__builtins__": {}}, env)


def ctx_of(names):
    return flint.fmpq_mpoly_ctx.get(tuple(names), "degrevlex")


# --- tasks ---------------------------------------------------------------------


def groebner_tasks(bin_dir, repeat, long_):
    systems = [("cyclic", 5), ("cyclic", 6), ("katsura", 6)] + ([("cyclic", 7)] if long_ else [])
    rows = []
    for fam, n in systems:
        r = kv(run(bin_dir, "groebner_timing", fam, n, "--repeat", repeat if n < 7 else 1))
        ours, size = float(r["f4_seconds"]), int(r["elements"])
        vars_, gens = (cyclic if fam == "cyclic" else katsura)(n)
        ref = singular_std(vars_, gens, repeat if n < 7 else 1)
        note = "" if ref is None or ref[1] == size else f" (sizes differ: {size} vs {ref[1]})"
        rows.append((f"Groebner {fam}-{n}, grevlex (F4, checked over Q)", ours, "Singular std", ref and ref[0], note))
    return rows


def groebner_cli_tasks(bin_dir, repeat, long_):
    """The user's path: `examples/groebner --vars ...` with the generators on
    standard input, the wall time of the whole process (parse, basis,
    print; best of N, one run for cyclic-7), the default `--algorithm auto`
    (F4 over Q, proved), beside Singular's std (and modStd for cyclic-7)."""
    systems = [("cyclic", 6), ("katsura", 6)] + ([("cyclic", 7)] if long_ else [])
    rows = []
    exe = os.path.join(bin_dir, "groebner")
    for fam, n in systems:
        vars_, gens = (cyclic if fam == "cyclic" else katsura)(n)
        text = "\n".join(gens) + "\n"
        reps = repeat if n < 7 else 1
        size = None

        def once():
            nonlocal size
            out = subprocess.run([exe, "--vars", ",".join(vars_), "--time-limit", "600"], input=text,
                                 check=True, capture_output=True, text=True).stdout
            size = len(out.splitlines()) - 1

        ours = best(once, reps)
        ref = singular_std(vars_, gens, reps)
        note = "" if ref is None or ref[1] == size else f" (sizes differ: {size} vs {ref[1]})"
        rows.append((f"`examples/groebner` {fam}-{n}, grevlex, whole process", ours, "Singular std", ref and ref[0], note))
        if n >= 7:
            ref = singular_modstd(vars_, gens)
            note = "" if ref is None or ref[1] == size else f" (sizes differ: {size} vs {ref[1]})"
            rows.append((f"`examples/groebner` {fam}-{n}, grevlex, whole process", ours, "Singular modStd", ref and ref[0], note))
    return rows


def factor_task(bin_dir, repeat):
    """Two rows. The headline compares equal work: `cold_seconds`, each of
    the 15 minors factored alone (no shared cache), as FLINT factors each
    from scratch. The batch figure, `factor_seconds`, reuses the factors
    found in one minor by trial division in the next (as the manifold
    pipeline does); FLINT has no such cache, so that row is labelled and
    is not the comparison of equal work."""
    r = kv(run(bin_dir, "minors", "--time", repeat))
    cold, batch = float(r["cold_seconds"]), float(r["factor_seconds"])
    ref = None
    if flint is not None:
        ctx = ctx_of(["w", "x", "y", "z"])
        gens = dict(zip(["w", "x", "y", "z"], ctx.gens()))
        ms = [to_flint(line, gens) for line in run(bin_dir, "minors").splitlines() if line.strip()]
        ref = best(lambda: [m.factor() for m in ms], repeat)
    return [
        ("factor the 15 uncancelled minors (degree 16), each alone (cold)", cold, "FLINT fmpq_mpoly.factor", ref, ""),
        ("factor the 15 minors as a batch (shared factor cache; not equal work)", batch,
         "FLINT fmpq_mpoly.factor, each alone", ref, ""),
    ]


def closed_form_tasks(bin_dir, repeat):
    r = kv(run(bin_dir, "closed_forms", "--repeat", max(repeat, 20)))
    ours = {"type_i": float(r["type_i"]), "type_3": float(r["type_3"])}
    refs = {"type_i": None, "type_3": None}
    if flint is not None:
        data = json.loads(run(bin_dir, "closed_forms", "--emit"))
        cvars = data["vars"]
        cctx = ctx_of(cvars)
        cgens = dict(zip(cvars, cctx.gens()))
        conds = [to_flint(c, cgens) for c in data["conditions"]]
        # Split each condition by its degree in the twelve coordinates.
        parts = []
        for c in conds:
            by = {}
            for exps, coef in c.to_dict().items():
                by.setdefault(sum(exps[:12]), {})[exps] = coef
            parts.append({d: cctx.from_dict(t) for d, t in by.items()})
        jobs = {"type_i": [], "type_3": []}
        for m in data["motions"]:
            mctx = ctx_of(m["vars"])
            mg = dict(zip(m["vars"], mctx.gens()))
            pts = [to_flint(p, mg) for p in m["points"]]
            if data["scaled"]:
                pts.append(mctx.from_dict({(0,) * len(m["vars"]): 1}))
            jobs[m["task"]].append((mctx, pts, to_flint(m["den"], mg)))

        def residuals(job):
            mctx, pts, den = job
            dens = [den * den, den, mctx.from_dict({(0,) * mctx.nvars(): 1})]
            ok = True
            for ps in parts:
                acc = mctx.from_dict({})
                for d, f in ps.items():
                    acc += f.compose(*pts, ctx=mctx) * dens[d]
                ok = ok and acc.is_zero()
            return ok

        for task, js in jobs.items():
            assert all(residuals(j) for j in js), "FLINT: a residual does not vanish"
            refs[task] = best(lambda: [residuals(j) for j in js], max(repeat, 20))
    return [
        ("type I xy: derive b, prove 12 residuals", ours["type_i"], "FLINT, residuals only", refs["type_i"], ""),
        ("type 3, two directions", ours["type_3"], "FLINT, residuals only", refs["type_3"], ""),
    ]


def fateman_tasks(bin_dir, repeat):
    rows = []
    for n in (16, 20):
        ours = min(float(kv(run(bin_dir, "fateman", n))["seconds"]) for _ in range(repeat))
        ref = None
        if flint is not None:
            ctx = flint.fmpq_mpoly_ctx.get(("x", "y", "z", "t"), "lex")
            x, y, z, t = ctx.gens()
            p = (1 + x + y + z + t) ** n
            q = p + 1
            ref = best(lambda: p * q, repeat)
        rows.append((f"Fateman n = {n}, product only", ours, "FLINT fmpq_mpoly", ref, ""))
    return rows


def verify_task(bin_dir, repeat):
    """The whole `tetrapair verify` (the release binary beside the
    examples' directory), wall and CPU time of the process; no reference
    system does this task, the goal is 0.3 s wall."""
    exe = os.path.join(os.path.dirname(os.path.normpath(bin_dir)), "tetrapair")
    if not os.path.exists(exe):
        return []
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeat):
        before = os.times()
        s = time.perf_counter()
        subprocess.run([exe, "verify", "--quiet"], check=True, capture_output=True)
        w = time.perf_counter() - s
        after = os.times()
        c = (after.children_user - before.children_user) + (after.children_system - before.children_system)
        wall, cpu = min(wall, w), min(cpu, c)
    return [("whole `tetrapair verify`, wall (goal 0.3 s)", wall, f"— (CPU {cpu * 1e3:.0f} ms, 2 cores)", None, "")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True, help="directory of tetrapair's release examples")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--long", action="store_true", help="also cyclic-7 (one run each)")
    ap.add_argument("--only", choices=["groebner"], help="only the Groebner rows")
    a = ap.parse_args()
    print(f"# python-flint {getattr(flint, '__version__', 'missing')}; Singular {'at ' + SINGULAR if SINGULAR else 'missing'}; "
          f"best of {a.repeat}; load average {os.getloadavg()[0]:.2f} at start", flush=True)
    rows = []
    rows += groebner_tasks(a.bin, a.repeat, a.long)
    rows += groebner_cli_tasks(a.bin, a.repeat, a.long)
    if a.only is None:
        rows += factor_task(a.bin, a.repeat)
        rows += closed_form_tasks(a.bin, a.repeat)
        rows += fateman_tasks(a.bin, a.repeat)
        rows += verify_task(a.bin, a.repeat)
    print("| task | tetrapair | reference | ratio |")
    print("|---|---|---|---|")
    for task, ours, refname, ref, note in rows:
        if ref is None and refname.startswith("—"):
            print(f"| {task} | {ours * 1e3:.2f} ms | {refname} | — |")
        elif ref is None:
            print(f"| {task} | {ours * 1e3:.2f} ms | {refname}: missing | — |")
        else:
            print(f"| {task} | {ours * 1e3:.2f} ms | {refname} {ref * 1e3:.2f} ms | {ours / ref:.2f}×{note} |")
    print(f"# load average {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    sys.exit(main())
