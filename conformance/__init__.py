"""Conformance suite for povrs.

Renders scenes with the real POV-Ray 3.7 and with a candidate renderer (povrs by
default), then scores each pair of images with SSIM and a few pixel statistics.
Run it with ``python -m conformance run``; ``pytest conformance`` runs the same
comparison as one test per manifest scene plus the suite's own unit tests.
"""
