# Shared by the fault scripts (source it): a check that counts failures, and a CSV test.
failures=0
check() {  # check WHAT CONDITION...
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; failures=$((failures + 1)); fi
}
# Every line of a CSV has as many fields as its header and ends with a newline.
whole_rows() {
  local file=$1
  [ -s "$file" ] && [ "$(tail -c 1 "$file" | od -An -c | tr -d ' ')" = '\n' ] &&
    awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$file"
}
