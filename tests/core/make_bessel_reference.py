#!/usr/bin/python3
"""Write SciPy (AMOS) reference values of J0, J1 of complex argument for
test_bessel_complex.cpp.

    /usr/bin/python3 tests/core/make_bessel_reference.py

rewrites tests/core/data/bessel_reference.txt with lines
    re(z) im(z) re(jve0) im(jve0) re(jve1) im(jve1)
where jve_n(z) = J_n(z) exp(-|Im z|) (scipy.special.jve), and a section of
Kelvin functions "kelvin x ber bei" (J0(x e^{3 pi i/4}) = ber x + i bei x),
computed with mpmath at 30 digits: scipy.special.ber/bei (Zhang & Jin's
specfun) are only good to about 5e-10 near x = 10, while scipy.special.jv
(AMOS) agrees with mpmath to 1e-15 there.
Points: the Womersley ray z = i^{3/2} a (the case MRNav needs), the real
axis, both sides of the method switches at |z| = 4 and 17, and random points
in every direction up to |z| = 60 (seeded).
"""
import os

import numpy as np
import mpmath
import scipy
from scipy import special


def main():
    rng = np.random.default_rng(7)
    womersley = np.exp(0.75j * np.pi) * np.concatenate([np.linspace(0.05, 60.0, 120)])
    real_axis = np.concatenate([np.linspace(0.1, 60.0, 60), -np.linspace(0.3, 30.0, 12)])
    ring = []
    for radius in (3.999, 4.001, 16.999, 17.001):
        ring.extend(radius * np.exp(1j * np.linspace(-np.pi, np.pi, 13)[:-1]))
    radius = rng.uniform(0.0, 60.0, 150)
    angle = rng.uniform(-np.pi, np.pi, 150)
    random = radius * np.exp(1j * angle)
    imaginary_axis = 1j * np.array([0.5, 3.0, 10.0, 25.0, -40.0])
    z = np.concatenate([womersley, real_axis, np.array(ring), random, imaginary_axis])

    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "data", "bessel_reference.txt"), "w") as out:
        out.write("# scipy %s special.jve, mpmath %s ber/bei, written by make_bessel_reference.py\n"
                  % (scipy.__version__, mpmath.__version__))
        for v in z:
            j0 = special.jve(0, v)
            j1 = special.jve(1, v)
            out.write("%.17g %.17g %.17g %.17g %.17g %.17g\n"
                      % (v.real, v.imag, j0.real, j0.imag, j1.real, j1.imag))
        mpmath.mp.dps = 30
        for x in np.linspace(0.0, 40.0, 81):
            ber = float(mpmath.ber(0, mpmath.mpf(x)))
            bei = float(mpmath.bei(0, mpmath.mpf(x)))
            out.write("kelvin %.17g %.17g %.17g\n" % (x, ber, bei))


if __name__ == "__main__":
    main()
