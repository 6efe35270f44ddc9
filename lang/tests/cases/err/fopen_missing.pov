#fopen Data "no_such_data.txt" read
#read (Data, V)
