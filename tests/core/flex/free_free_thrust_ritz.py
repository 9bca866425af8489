#!/usr/bin/python3
"""Second method for tests/core/flex/axial_load_test.cpp (AFreeFreeBeamUnderADeadThrust...):
the critical dead thrust of a uniform free-free beam, N(x) = T x / L (thrust at the base,
inertia relief), by Rayleigh-Ritz on the analytic free-free bending modes.

    /usr/bin/python3 tests/core/flex/free_free_thrust_ritz.py
    -> 4 modes 17.3934, 6 modes 17.2958, 8 modes 17.2658, 10 modes 17.2535 (T_cr L^2 / EI)
"""
import numpy as np
from scipy.linalg import eigh
from scipy.optimize import brentq

roots = [brentq(lambda b: np.cos(b) * np.cosh(b) - 1, (n + 0.5) * np.pi - 0.5, (n + 0.5) * np.pi + 0.5)
         for n in range(1, 11)]


def mode(b):
    s = (np.cosh(b) - np.cos(b)) / (np.sinh(b) - np.sin(b))
    d1 = lambda x: b * (np.sinh(b * x) - np.sin(b * x) - s * (np.cosh(b * x) + np.cos(b * x)))
    d2 = lambda x: b * b * (np.cosh(b * x) - np.cos(b * x) - s * (np.sinh(b * x) - np.sin(b * x)))
    return d1, d2


x = np.linspace(0.0, 1.0, 20001)
for n in (4, 6, 8, 10):
    ms = [mode(b) for b in roots[:n]]
    K = np.array([[np.trapz(ms[i][1](x) * ms[j][1](x), x) for j in range(n)] for i in range(n)])
    G = np.array([[np.trapz(x * ms[i][0](x) * ms[j][0](x), x) for j in range(n)] for i in range(n)])
    w = eigh(K, G, eigvals_only=True)
    print(f"{n} modes: T_cr L^2/EI = {w[w > 0].min():.4f}")
