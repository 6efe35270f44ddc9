#fopen Data "data.txt" read
#read (Data, S, N, V, F, Extra)
#ifndef (Data) #debug "closed at the end\n" #end
#read (Data, More)
