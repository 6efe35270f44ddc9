// Lexer coverage: numbers, strings, nested comments, keywords and identifiers.
/* outer /* nested */ still a comment */
sphere { <0, .5, 5.>, 1e2 } 2.5E-1 "a\"b" My_Ident
a<=b a>=b a!=b !x
