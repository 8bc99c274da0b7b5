"""Frontier exploration: EWFD frontier detection over the C++ core (``ewfd``), the
interruptible frontier explorer (``explorer``) and recorded explorations for tests and
benchmarks (``replay``)."""
