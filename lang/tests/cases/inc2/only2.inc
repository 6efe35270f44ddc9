// Found by appending .inc to "only2".
#declare Only2 = "yes";
