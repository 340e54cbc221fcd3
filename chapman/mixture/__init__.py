"""Binary mixtures: collision integrals between unlike species, HCS, tracer diffusion.

Status: the pair collision integrals (``pair.py``), the homogeneous cooling state at
Maxwellian order (``hcs.py``: partial temperatures, cooling rate) and tracer diffusion at any
Sonine order (``tracer.py``, the x1 -> 0 limit) exist; the full Garzó–Dufty Chapman–Enskog
systems of the mixture at finite x1 (issue 4) are still to be built on them.
"""
