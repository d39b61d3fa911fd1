# What a table's header line says: the count before a word ("8 samples", "51 overloads").
header_count(f, word) = system("awk 'NR == 1 { for (i = 2; i <= NF; i++) if ($i ~ /^".word."/) { print $(i - 1); exit } }' ".f)
# Whether a file is there (a workflow of one preparation has no other preparation's tables).
file_exists(f) = system("test -f '".f."' && echo 1 || echo 0") + 0
# Whether a profile table is of one sample: its errors over samples are nan (none drawn).
one_sample(f) = file_exists(f) ? (header_count(f, "samples") + 0 < 2) : 0
