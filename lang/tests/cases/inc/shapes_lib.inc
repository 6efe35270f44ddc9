// Included by err/nested_macro_error.pov: the error is two macro calls deep.
#macro Inner(S) S * Undefined_Scale #end
#macro Outer(S) Inner(S + 1) #end
