#macro Down(N) #local R = Down(N + 1); R #end
#declare X = Down(0);
