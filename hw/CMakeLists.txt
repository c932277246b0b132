# hw: placeholder until its component lands
