# sources of sim/render are added by its owner
