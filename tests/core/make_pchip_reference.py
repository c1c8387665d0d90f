#!/usr/bin/python3
"""Write SciPy PchipInterpolator reference vectors for test_pchip.cpp.

Run with Debian's interpreter (it has numpy and scipy):
    /usr/bin/python3 tests/core/make_pchip_reference.py
It rewrites tests/core/data/pchip_reference.txt. The RNG is seeded, so the
file only changes when SciPy's answers do.

Format, one record per line, values separated by spaces:
    case <name>
    x ... / y ... / slopes ...            the data and SciPy's node slopes
    query ... / value ... / d1 ... / d2 ... / d3 ...
    end
Queries include the nodes, points inside every interval and points outside
[x0, xn] (SciPy's extrapolate=True continues the end cubics).
"""
import os

import numpy as np
import scipy
from scipy.interpolate import PchipInterpolator


def fmt(values):
    return " ".join("%.17g" % v for v in values)


def write_case(out, name, x, y, rng):
    p = PchipInterpolator(x, y, extrapolate=True)
    slopes = p.derivative()(x)
    # Node slopes straight from SciPy's construction, not re-derived.
    if hasattr(PchipInterpolator, "_find_derivatives"):
        slopes = PchipInterpolator._find_derivatives(x, y)
    inside = np.concatenate([x[:-1] + f * np.diff(x) for f in (0.13, 0.5, 0.87)])
    span = x[-1] - x[0]
    outside = np.array([x[0] - 0.2 * span, x[0] - 1e-3 * span, x[-1] + 1e-3 * span,
                        x[-1] + 0.2 * span])
    query = np.concatenate([x, inside, outside, rng.uniform(x[0], x[-1], 20)])
    out.write("case %s\n" % name)
    out.write("x %s\n" % fmt(x))
    out.write("y %s\n" % fmt(y))
    out.write("slopes %s\n" % fmt(slopes))
    out.write("query %s\n" % fmt(query))
    for label, order in (("value", 0), ("d1", 1), ("d2", 2), ("d3", 3)):
        out.write("%s %s\n" % (label, fmt(p(query, order))))
    out.write("end\n")


def main():
    rng = np.random.default_rng(20240611)
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "data", "pchip_reference.txt")
    with open(path, "w") as out:
        out.write("# SciPy %s PchipInterpolator reference, written by make_pchip_reference.py\n"
                  % scipy.__version__)
        for n in (3, 4, 7, 25, 60):
            x = np.sort(rng.uniform(-5.0, 5.0, n))
            write_case(out, "random_%d" % n, x, rng.normal(0.0, 2.0, n), rng)
        for n in (5, 40):
            x = np.cumsum(rng.uniform(0.05, 1.0, n))
            write_case(out, "monotone_increasing_%d" % n, x, np.cumsum(rng.uniform(0.0, 3.0, n)), rng)
            write_case(out, "monotone_decreasing_%d" % n, x, -np.cumsum(rng.exponential(1.0, n)), rng)
        # Plateaus and repeated values exercise the zero-slope rules.
        x = np.arange(10.0) + rng.uniform(0.0, 0.4, 10)
        write_case(out, "plateaus", x, np.array([0, 0, 1, 1, 1, 3, 2, 2, 5, 5.0]), rng)
        write_case(out, "two_points", np.array([1.0, 2.5]), np.array([-1.0, 4.0]), rng)
        # End rules: |d| > 3|m0| with secants of opposite sign (clipped to 3 m0)
        # at both ends, and a three-point estimate of the wrong sign (set to 0).
        write_case(out, "end_limiter", np.array([0.0, 1.0, 1.1, 2.0, 2.1, 2.2, 3.2]),
                   np.array([0.0, 0.1, -1.0, -0.5, 2.0, 0.9, 1.0]), rng)
        write_case(out, "end_sign_rule", np.array([0.0, 1.0, 1.1, 1.2]),
                   np.array([0.0, 0.1, 2.6, 2.7]), rng)


if __name__ == "__main__":
    main()
