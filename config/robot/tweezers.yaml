# Fingertip skin, friction and tweezers spring (issue 3), read by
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
  # The squeeze at the grip [N] below which the tips stay fully open. Chosen above the
  # grip force that holds the 12 g tweezers in soft-finger contact against gravity
  # (about 2.3 N with this skin), so the tips stay open while the grip is stiffened,
  # and closing still fits within the fingers' 12 N output (paper, Sec. IV-A) [assumption].
  preload: 4.0
  # [N per m of tip gap]: closed at 4 + 300 * 0.015 = 8.5 N [assumption].
  stiffness: 300.0
  # Tip gap when open [m] (docs/frames.md: about 15 mm covers the grain's y offset).
  max_opening: 0.015
