"""chapman: Chapman–Enskog transport coefficients of granular gases at any Sonine order.

The symbolic engine (this package) derives them from the inelastic Boltzmann collision
integral; ``coeffs_generated`` holds the numba code it emits; ``solvers`` and ``sim``
build on them. Start with ``chapman.api``.
"""

__version__ = "0.1.0"
