# What a table's header line says: the count before a word ("8 samples", "51 overloads").
header_count(f, word) = system("awk 'NR == 1 { for (i = 2; i <= NF; i++) if ($i ~ /^".word."/) { print $(i - 1); exit } }' ".f)
