"""Conformance suite for povrs.

Renders scenes with the real POV-Ray 3.7 and with a candidate renderer (povrs by
default), then scores each pair of images with SSIM, worst-block SSIM, FLIP and a few
pixel statistics. ``python -m conformance run`` scores the manifest (or given scenes),
``python -m conformance corpus DIR`` scores a whole folder of sample scenes into a
scoreboard, and ``python -m conformance expr FILE`` compares expression evaluation;
``pytest conformance`` runs one test per manifest scene plus the suite's own tests.
"""
