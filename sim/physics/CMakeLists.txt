# sources of sim/physics are added by its owner
