"""The firmware arithmetic as it was before issue 16 (the digit loops), frozen.

Kept only so tests/core/test_oldpath.py can prove the faster forms in hp67 equal
to it on random arguments; nothing in hp67 imports it.
"""
