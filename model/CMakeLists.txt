# model: placeholder until its component lands
