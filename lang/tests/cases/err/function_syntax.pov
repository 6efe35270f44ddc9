#declare F = function(x, y) { x * (y + }
