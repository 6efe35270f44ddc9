#declare Level = 4;
#if (Level > 3)
  #error concat("level ", str(Level, 0, 0), " is too high")
#end
