#declare F = function(x) { frob(x) + 1 }
