#declare F = function(a, b) { a + b }
#declare V = F(1);
