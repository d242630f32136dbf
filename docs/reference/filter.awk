#!/usr/bin/awk -f
# Doxygen's filter for opengeom's headers (docs/reference/Doxyfile). Every line stays where it is;
# words are only added at the end of comment lines:
# - the /// comment that opens a header and begins "Name:" describes the class Name of that
#   header when no /// comment stands right above the class: the filter adds \class ns::Name;
# - a class that gallery scenes use gets "See \ref PAGE." in its comment: the pages that
#   scripts/reference writes are listed in the file $OG_REFERENCE_SCENES ("og::Name PAGE" a line).
# With -v classes=1 it prints the qualified name of every class the header defines instead.
BEGIN {
  list = ENVIRON["OG_REFERENCE_SCENES"]
  if (list != "") while ((getline entry < list) > 0) { split(entry, f, " "); page[f[1]] = f[2] }
}
{ line[NR] = $0 }
END {
  top_end = 0
  while (top_end < NR && line[top_end + 1] ~ /^\/\/\//) top_end++
  top = ""
  if (top_end > 0 && match(line[1], /^\/\/\/ *[A-Za-z0-9_]+:/)) { top = line[1]; sub(/^\/\/\/ */, "", top); sub(/:.*/, "", top) }
  depth = 0
  for (i = 1; i <= NR; i++) {
    if (match(line[i], /^namespace [A-Za-z0-9_:]+ *\{/)) {
      n = line[i]; sub(/^namespace /, "", n); sub(/ *\{.*/, "", n); space[++depth] = n; continue
    }
    if (line[i] ~ /^\} *\/\/ *namespace/ && depth > 0) { depth--; continue }
    if (line[i] !~ /^(class|struct) +[A-Za-z0-9_]+/ || line[i] ~ /;[ \t]*$/) continue
    name = line[i]; sub(/^(class|struct) +/, "", name); sub(/[^A-Za-z0-9_].*/, "", name)
    full = ""
    for (d = 1; d <= depth; d++) full = full space[d] "::"
    full = full name
    if (classes) { print full; continue }
    start = (i > 1 && line[i - 1] ~ /^template/) ? i - 1 : i
    if (start > 1 && line[start - 1] ~ /^[ \t]*\/\/\//) { last = start - 1; words = "" }
    else if (top != "" && name == top) { last = top_end; words = " \\class " full }
    else continue  # undocumented: Doxygen says so
    if (full in page) words = " See \\ref " page[full] "." words
    line[last] = line[last] words
  }
  if (!classes) for (i = 1; i <= NR; i++) print line[i]
}
