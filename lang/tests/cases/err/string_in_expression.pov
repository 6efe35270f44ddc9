#declare Label = "ten";
#declare N = 10 + Label;
