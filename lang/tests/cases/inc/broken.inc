// Included by err/error_in_include.pov: the error is reported with the include chain.
#declare Size = 2;
#declare Area = Size * Sise;
