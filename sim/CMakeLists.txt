# sim: placeholder until its component lands
