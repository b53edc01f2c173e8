# tests of sim/scenario are added by its owner
