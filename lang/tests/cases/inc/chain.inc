// Included by the missing-include case: the error is two levels down.
#macro Load(F)
  #include F
#end
