# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""Our semi-implicit LCP simulator (Section IV, Appendix A): the second simulation backend.

One control period h (60 Hz, no substeps) per step:

1. kinematics (:mod:`.kinematics`): joint placements of the pinocchio model;
2. collision (:mod:`.contacts`): the robot's spheres and boxes against the terrain items;
3. constraint rows (:mod:`.rows`): contact normal and two friction rows per contact point,
   joint-limit rows, each with bounds (lambda_lo, lambda_hi) as in Eq. 8;
4. the LCP of Eq. 8 on the Delassus operator J M^-1 J^T, solved by Erleben's projected
   Gauss-Seidel (:mod:`.pgs`); an enumeration solver (:mod:`.exact`) checks it on small problems;
5. semi-implicit Euler on generalized velocities, then positions (:mod:`.dynamics`,
   :mod:`.backend`); steps 2-4 run as one compiled call (:mod:`.kernel`).

:mod:`.bodies` builds single free bodies (a box) as robot models for analytic checks.
"""
