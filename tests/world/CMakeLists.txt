# tests of sim/world are added by its owner
