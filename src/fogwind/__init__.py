"""fogwind: software for automated fiber-optic-gyroscope coil winding.

SI units inside (N, m, s, rad, kg); conversions for user-facing units live in
:mod:`fogwind.units`.
"""

__version__ = "0.1.0"
