# Fingertip skin, friction and tweezers spring, read by
# model::grip_model_from_yaml_file. Masses and geometry are in hand.urdf.
skin:
  # Silicone rubber of hardness 30 (the paper's softer finger, Sec. IV-B; we read its
  # "mu 30" as Shore A 30). Young's modulus from Gent's relation: 1.14 MPa.
  shore_a: 30
  # Hemispherical fingertip radius a and skin thickness b [m] [assumption; Eq. 6 needs
  # a > b].
  radius: 0.008
  thickness: 0.003
friction:
  # Silicone on steel, static and dynamic [assumption: typical values for soft silicone
  # on polished metal are 0.5..1.5].
  mu_ts: 0.8
  mu_td: 0.6
spring:
  # The squeeze at the grip [N] below which the tips stay fully open. The grip that holds
  # the tweezers in soft-finger contact also fights the spring, so the spring sets how
  # hard the hand may accelerate in the air: the 12 g tool's weight alone takes ~3 N mm
  # of the moment about the passive joint, and at 4 N (air grip ~3.6 N, held moment
  # ~5 N mm) almost nothing is left for the hand's motion (the servo, limited to what
  # the grip holds, cannot reach the grain within 200 ms).
  # 7 N is a stiff pair of precision tweezers (a few N to start closing, like common
  # steel tweezers squeezed at the grip, 30 mm from the rear end) [assumption]: at the
  # air grip (~6.6 N) the skin holds ~12 N mm, ~2.5 times the weight's share.
  preload: 7.0
  # [N per m of tip gap]: closed at 7 + 250 * 0.015 = 10.75 N, and the closing squeeze
  # (5 % more) stays within the fingers' 12 N output (paper, Sec. IV-A) [assumption].
  stiffness: 250.0
  # Tip gap when open [m] (docs/frames.md: about 15 mm covers the grain's y offset).
  max_opening: 0.015
