#declare deprecated "use Nice_Red instead" Old_Red = <1, 0, 0>;
#declare Nice_Red = <1, 0, 0>;
sphere { 0, 1 pigment { rgb Old_Red } }
sphere { 0, 1 pigment { rgb Nice_Red } finish { Nice_Red } }
