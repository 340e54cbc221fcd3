"""Binary mixtures: collision integrals between unlike species and the HCS (first stage).

Status: the pair collision integrals (``pair.py``) and the homogeneous cooling state at
Maxwellian order (``hcs.py``: partial temperatures, cooling rates) exist; the Chapman–Enskog
systems of the mixture (issue 4) are still to be built on them.
"""
