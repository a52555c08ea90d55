# Flight planner (Section VII, Appendix B): one entry per aerial behavior. Units SI, world REP-103
# (x forward, y left, z up). `rotation-control plan NAME` reads the entry NAME.
back_flip:
  solver: ipopt               # ipopt (fast, exact derivatives) or gauss_newton (the paper's)
  integrator: hermite_simpson # or rk4; euler is Eq. 10 as printed (O(h): cm errors here)
  friction: 0.8               # mu [-] of the friction pyramid
  com_distance: [0.12, 0.36]  # m, bounds on |c - support centre| in the contact stages
  stages:                     # Fig. 3; timings stand in for the reference motion's phases
    takeoff: {duration: 0.30, steps: 20}   # s, RK4 steps
    flight: {duration: 0.40}               # s, ballistic
    landing: {duration: 0.30, steps: 20}   # s, RK4 steps
  splines:                    # B-spline control points per stage (Appendix B: pf, pe, pv); each
                              # optional (code default: planner/trajectory_problem.py SPLINE_POINTS)
    force_points: 7
    radii_points: 5
    rotation_points: 5
  weights:                    # Wy [1/u^2, u: each state component's unit] required; the three Wu
                              # optional (code default: trajectory_problem.py EFFORT_WEIGHTS)
    boundary: 1.0e+4          # Wy at fixed ends (y0, ya, y1): meet the phase transitions
    estimate: 1.0e+3          # Wy at the landing's start: the touch-down reference, estimated
    path: 1.0e-2              # Wy at interior knots: loose tracking of the reference
    force: 1.0e-4             # Wu [1/N^2] on force control points: effort
    radii_rate: 1.0           # Wu [s^2/m^2] on radii-rate control points: inertia shaping effort
    rotation_rate: 0.1        # Wu [s^2/rad^2] on ellipsoid rotation-rate control points
  start_pose: crouch          # y0: at rest in this pose on the take-off support
  end_pose: stand             # y1: at rest in this pose on the landing support
  reference:                  # key states of the reference motion (in lieu of motion capture)
    turns: -1                 # full turns about y in flight (negative: backwards)
    takeoff:
      com: [-0.03, 0.0, 0.30]       # m, from the take-off support centre
      excursion: [0.0, -0.45, 0.0]  # rad, leaning back at lift-off
      pose: stand                   # whose inertia the body has at lift-off
    tuck:
      radii_scale: [0.85, 1.0, 0.85]  # of the landing pose's ellipsoid radii
      window: [0.25, 0.75]            # fraction of the flight spent tucked
    touchdown:
      com: [0.02, 0.0, 0.29]        # m, from the landing support centre
      excursion: [0.0, 0.40, 0.0]   # rad, wrapped: -2 pi + 0.40 turned since standing
      pose: crouch
    landing_support: [-0.15, 0.0, 0.0]  # m, landing support centre from the take-off one
  # Used when no robot model is given (tests, plain numbers): mass, pose ellipsoids, feet.
  fallback:
    mass: 3.92                # kg
    poses:                    # radii [m] and rotation vector [rad] of each pose's ellipsoid
      stand: {radii: [0.0486, 0.1261, 0.3287], rotation: [0.0, -0.0193, 0.0], com: [0.0, 0.0, 0.270]}
      crouch: {radii: [0.0912, 0.1261, 0.2499], rotation: [0.0, 0.0975, 0.0], com: [0.005, 0.0, 0.195]}
    contacts:                 # m, from the support centre: heel and toe of each foot
      - [-0.06, 0.04, 0.0]
      - [0.06, 0.04, 0.0]
      - [-0.06, -0.04, 0.0]
      - [0.06, -0.04, 0.0]
