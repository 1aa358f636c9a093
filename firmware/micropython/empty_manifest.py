# Nothing frozen: the plain interpreter (scripts/build_micropython.py).
