"""Compiled inner loop for large swarms: numba cell-list and Verlet-list kernels."""
