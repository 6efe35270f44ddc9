"""Tests of the conformance suite and, through it, of povrs on the scene corpus."""
