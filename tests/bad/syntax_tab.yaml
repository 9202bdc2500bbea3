robot:
	radius: 0.4
