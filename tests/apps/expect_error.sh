#!/usr/bin/env bash
# expect_error.sh REGEX COMMAND...: passes when COMMAND exits non-zero and its output matches REGEX
# (and, with EXPECT_NO_OUTPUT=DIR, when the refused run left no DIR behind).
regex=$1; shift
out=$("$@" 2>&1); rc=$?
echo "$out"
if [ $rc -eq 0 ]; then echo "expected a non-zero exit, got 0"; exit 1; fi
if ! grep -qE -- "$regex" <<<"$out"; then echo "output does not match: $regex"; exit 1; fi
if [ -n "${EXPECT_NO_OUTPUT:-}" ] && [ -e "$EXPECT_NO_OUTPUT" ]; then
  echo "the refused run left $EXPECT_NO_OUTPUT behind"; exit 1
fi
echo "exit $rc with the expected message"
