#declare Radius = 1;
#declare Diameter = 2 * Radus;
