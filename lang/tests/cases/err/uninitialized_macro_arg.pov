#macro Show(X) #debug str(X, 0, 0) #end
Show(NotYetDeclared)
