#!/usr/bin/env bash
# Every section of docs/physics.md that the sources cite must exist.
#
# usage: check_citations.sh REPO_ROOT [PHYSICS_MD]
#
# Collects the citations of the physics document ("physics.md" followed by a section
# number, with or without the section sign, e.g. "physics.md" + " §2.5", "§4.2-§4.5",
# "§5.1–5.2", "§2.3, §2.4", "4.1 and 4.6"; a citation broken across two comment lines
# is joined) in include/, examples/, tests/, bench/, docs/, scripts/ and README.md,
# leaving out docs/physics.md itself. A range a.b-a.c stands for every section from a.b
# to a.c. Each cited number must start a Markdown heading of PHYSICS_MD (default
# REPO_ROOT/docs/physics.md): one or more '#', blanks, the number, a blank.
# Exit 0 with a count when all resolve; exit 1 listing file:line and the missing section
# otherwise; exit 2 on bad usage.
set -euo pipefail
export LC_ALL=C

if [[ $# -lt 1 || $# -gt 2 || ! -d $1 ]]; then
  echo "usage: $0 REPO_ROOT [PHYSICS_MD]" >&2
  exit 2
fi
root=$(cd "$1" && pwd)
doc=${2:-$root/docs/physics.md}
if [[ ! -f $doc ]]; then
  echo "check_citations: $doc does not exist" >&2
  exit 1
fi

# Section numbers that head a heading of the document.
declare -A heading=()
while IFS= read -r n; do
  heading[$n]=1
done < <(grep -E '^#+[[:space:]]+[0-9]+(\.[0-9]+)*[[:space:]]' "$doc" |
         sed -E 's/^#+[[:space:]]+([0-9]+(\.[0-9]+)*)[[:space:]].*/\1/')

# Files to scan (text files that mention the document), relative to the root.
cd "$root"
scan=()
for p in include examples tests bench docs scripts README.md; do
  [[ -e $p ]] && scan+=("$p")
done
self=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")
files=()
if ((${#scan[@]})); then
  while IFS= read -r f; do
    [[ $f == docs/physics.md || $root/$f == "$self" ]] && continue
    files+=("$f")
  done < <(grep -rIl -e 'physics\.md' -- "${scan[@]}" | sort)
fi

# One record per line that cites the document: file, line, text. A line ending in
# "physics.md" is joined with the next one (comment leader removed).
records() {
  awk -v F="$1" '
    {
      if (pending) {
        t = $0
        sub(/^[ \t]*((\/\/+!?|#+|\*+|--)[ \t]*)?/, "", t)
        buf = buf " " t
      } else {
        buf = $0
        start = NR
      }
      if ($0 ~ /physics\.md[ \t]*$/) { pending = 1; next }
      pending = 0
      if (buf ~ /physics\.md/) printf "%s\t%d\t%s\n", F, start, buf
    }
    END { if (pending) printf "%s\t%d\t%s\n", F, start, buf }
  ' "$1"
}

num='[0-9]+(\.[0-9]+)*'
cite="physics\\.md[[:space:]]+(§)?$num((,[[:space:]]*§$num)|([[:space:]]*(-|–)[[:space:]]*(§)?$num)|([[:space:]]+and[[:space:]]+(§)?$num))*"

# The section numbers of one citation, ranges expanded.
sections() {
  local c=$1 part a b pre lo hi i
  c=${c#physics.md}
  c=${c//§/}
  c=${c//–/-}
  c=${c// and /,}
  c=${c//[[:space:]]/}
  IFS=, read -r -a parts <<< "$c"
  for part in "${parts[@]}"; do
    if [[ $part == *-* ]]; then
      a=${part%%-*}
      b=${part#*-}
      if [[ $a == *.* && $b == *.* && ${a%.*} == "${b%.*}" ]]; then
        pre=${a%.*}
        lo=${a##*.}
        hi=${b##*.}
        if ((10#$lo <= 10#$hi)); then
          for ((i = 10#$lo; i <= 10#$hi; ++i)); do echo "$pre.$i"; done
          continue
        fi
      fi
      echo "$a"
      echo "$b"
    else
      echo "$part"
    fi
  done
}

n_cites=0
n_refs=0
missing=0
declare -A distinct=()
for f in "${files[@]}"; do
  while IFS=$'\t' read -r file line text; do
    while IFS= read -r c; do
      [[ -z $c ]] && continue
      n_cites=$((n_cites + 1))
      while IFS= read -r s; do
        n_refs=$((n_refs + 1))
        distinct[$s]=1
        if [[ -z ${heading[$s]:-} ]]; then
          echo "$file:$line: cites physics.md §$s, which has no heading in $doc"
          missing=$((missing + 1))
        fi
      done < <(sections "$c")
    done < <(grep -oE -- "$cite" <<< "$text" || true)
  done < <(records "$f")
done

if ((missing > 0)); then
  echo "check_citations: $missing of $n_refs section references unresolved" \
       "($n_cites citations in ${#files[@]} files)"
  exit 1
fi
if ((n_cites == 0)); then
  echo "check_citations: no citations found under $root (wrong root?)" >&2
  exit 1
fi
echo "check_citations: $n_cites citations checked ($n_refs section references," \
     "${#distinct[@]} distinct sections, ${#files[@]} files): all resolve to headings of $doc"
