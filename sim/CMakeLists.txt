tweezers_add_child_dirs()
