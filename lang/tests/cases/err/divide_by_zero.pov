#declare Zero = 0;
#declare Q = 1 / Zero;
#declare R = Q + Infinity;
