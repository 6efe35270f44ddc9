// Shadowed by inc/which.inc, so never read by the cases.
#declare Which = "inc2";
#declare OnlyInc2 = 1;
