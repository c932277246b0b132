# What each mechanism of the paper is worth: the shipped pipeline against one mechanism
# taken out at a time, every variant on the same trial seeds (services/study/README.md).
#   tweezers-study run config/studies/ablations.yaml --trials 200
name: ablations
description: each of the paper's mechanisms taken out in turn, paired against the shipped pipeline
scenarios: [plane_slide, upward, downward]
trials: 20
seed: 4711
baseline: shipped
variants:
  - name: shipped
  - name: eq10_off
    claim: "grasping mostly works without Eq. 10; Eq. 10 makes the motion after touchdown smoother (Sec. III-B-1)"
    set:
      servo.plane.a: 0
  - name: phase1_off
    claim: "upward: phase I (following the fast grain) before phase II (the grasp) is needed (Sec. III-B-2)"
    set:
      servo.strategy.phase2_speed_px_s: 1.0e9
  - name: phase2_off
    claim: "upward: the slow-grain phase II closes the grasp (Sec. III-B-2); here phase II never starts"
    set:
      servo.strategy.phase2_speed_px_s: 1.0e-6
  - name: feedforward_off
    claim: "the target's image velocity feed-forward (xidot_d of Eq. 8) is needed to keep up"
    set:
      servo.law.feedforward: false
  - name: one_grip_force
    claim: "per-phase grip force: lighter on the plane so the passive joint turns at touchdown (Sec. III-A)"
    # The servo lightens the grip when the tip is touch_height_m over the table; at 0 it
    # does so only while the tip presses into the table, so the air grip holds nearly
    # throughout (the config has no key for one grip in every phase).
    set:
      servo.plane.touch_height_m: 0
  - name: plane_touchdown
    claim: "the tips touch the table before closing and slide on it, the passive joint in point contact (Sec. III-A, Fig. 9)"
    # Off as shipped (the tips stay ~5 mm over the table): this turns the servo's touchdown
    # aim on (config/services/servo.yaml plane.touchdown).
    set:
      servo.plane.touchdown: true
  - name: grip_moment_limit_full
    claim: "the hand's acceleration is limited to what the grip holds (Sec. III-A)"
    # 1.0 is the whole held moment, the largest the servo accepts: the limit loosened, not removed.
    set:
      servo.limits.grip_moment_fraction: 1.0
  - name: intercept_plan_off
    claim: "downward: the planned intercept (meet the grain at its speed)"
    set:
      servo.downward.meet_margin_px: 0
  # The shipped scenarios use the paper's choice (plane 30, upward and downward 50) with
  # the servo assuming 30 everywhere; these two give every scenario one silicone the
  # servo knows.
  - name: soft_fingers_30_known
    claim: "the softer silicone (30) for every case, the servo told so"
    set:
      scenario.fingers.shore_a: 30
      tool.skin.shore_a: 30
  - name: hard_fingers_50_known
    claim: "the harder silicone (50) for every case, the servo told so"
    set:
      scenario.fingers.shore_a: 50
      tool.skin.shore_a: 50
  - name: rigid_fingers
    claim: "soft fingers: the passive joint (soft-finger -> point contact) absorbs the touch (Sec. II); here the contact cannot turn"
    set:
      sim.world.rigid_fingers: true
