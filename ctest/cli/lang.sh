#!/bin/sh
# lang.sh CHAPTER_EXE...: the language of --list-scenes, --list-exercises, --list-params and --help
# (issue 32). For every chapter: --lang ro translates every scene's description, every question, every
# parameter's help and every option's help, and LANG=ro_RO.UTF-8
# gives the same text without --lang; English stays the default (the C locale, where gettext
# ignores LANGUAGE too), and --lang en wins over a Romanian locale. Names, sections and the
# options themselves are the same in both languages.
set -u
fail=0
no() { echo "FAIL $*"; fail=1; }
for exe in "$@"; do
  ch="$(basename "$exe")"
  en="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --list-scenes)" || no "$ch: --list-scenes"
  ro="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --list-scenes)" || no "$ch: --lang ro --list-scenes"
  roenv="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=ro_RO.UTF-8 "$exe" --list-scenes)"
  [ "$ro" = "$roenv" ] || no "$ch: LANG=ro_RO.UTF-8 does not give what --lang ro gives"
  [ "$(env -u LC_ALL -u LC_MESSAGES LANGUAGE=ro LANG=C "$exe" --list-scenes)" = "$en" ] ||
    no "$ch: LANGUAGE=ro under the C locale is not English (gettext ignores LANGUAGE there)"
  [ "$(env -u LANGUAGE -u LC_ALL LANG=ro_RO.UTF-8 "$exe" --lang en --list-scenes)" = "$en" ] || no "$ch: --lang en is not English"
  [ "$(env -u LC_ALL -u LC_MESSAGES LANG=ro_RO.UTF-8 LANGUAGE=en "$exe" --list-scenes)" = "$en" ] || no "$ch: LANGUAGE=en is not English"
  [ "$(echo "$en" | wc -l)" = "$(echo "$ro" | wc -l)" ] || no "$ch: a different number of scenes"
  # Line by line: the same name and section, another description.
  echo "$en" > /tmp/lang_en.$$
  echo "$ro" > /tmp/lang_ro.$$
  paste -d '\n' /tmp/lang_en.$$ /tmp/lang_ro.$$ | while read -r e && read -r r; do
    [ "$(echo "$e" | awk '{print $1, $2}')" = "$(echo "$r" | awk '{print $1, $2}')" ] || echo "FAIL $ch: '$e' and '$r' name different scenes"
    [ "$e" != "$r" ] || echo "FAIL $ch: not translated: $e"
  done > /tmp/lang_out.$$
  if [ -s /tmp/lang_out.$$ ]; then cat /tmp/lang_out.$$; fail=1; fi
  # --list-exercises: every question translated, each naming its section.
  een="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --list-exercises)"
  ero="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --list-exercises)"
  [ "$(echo "$een" | wc -l)" = "$(echo "$ero" | wc -l)" ] || no "$ch: a different number of exercises"
  echo "$een" | while read -r flag id rest; do
    r="$(echo "$ero" | grep -F -- "$flag $id  " | head -1)"
    [ -n "$r" ] || { echo "FAIL $ch: no Romanian line for $flag $id"; continue; }
    [ "$r" != "$flag $id  $rest" ] || echo "FAIL $ch: not translated: $flag $id"
    echo "$r" | grep -Eq "(1\.1|secțiunea [0-9.]+|din [0-9.]+\.)" || echo "FAIL $ch: $flag $id names no section: $r"
  done > /tmp/lang_out.$$
  if [ -s /tmp/lang_out.$$ ]; then cat /tmp/lang_out.$$; fail=1; fi
  # --list-params of every scene: each parameter's help translated (its key, default and range not).
  pen="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --scene all --list-params)"
  pro="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --scene all --list-params)"
  echo "$pen" > /tmp/lang_en.$$
  echo "$pro" > /tmp/lang_ro.$$
  paste -d '\n' /tmp/lang_en.$$ /tmp/lang_ro.$$ | while IFS= read -r e && IFS= read -r r; do
    [ "$e" != "$r" ] || echo "FAIL $ch --list-params: not translated: $e"
    # A scene's key or drag: translated, the parameter it changes (in parentheses) the same.
    case "$e" in "  key "*|*"-drag: "*) [ "${e##*(}" = "${r##*(}" ] || echo "FAIL $ch --list-params: another parameter: $r"; continue ;; esac
    case "$e" in "  (no parameters)") ;; "  "*) [ "$(echo "$e" | awk '{print $1, $2}')" = "$(echo "$r" | awk '{print $1, $2}')" ] ||
      echo "FAIL $ch --list-params: another parameter or default: $r" ;; esac
  done > /tmp/lang_out.$$
  if [ -s /tmp/lang_out.$$ ]; then cat /tmp/lang_out.$$; fail=1; fi
  # --exercise all and --example all: the worked steps too, in every chapter: as many lines as in
  # English, and no English word left, the answer's line ("Răspuns:") included (i18n.answers
  # checks its keys and values one by one).
  for what in exercise example; do
    xen="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --$what all | grep -v ' ms')"
    xro="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --$what all | grep -v ' ms')"
    [ "$(echo "$xen" | wc -l)" = "$(echo "$xro" | wc -l)" ] || no "$ch --$what all: another number of lines in Romanian"
    left="$(echo "$xro" | grep -E -w 'the|and|is|of|with|to|from|by|at|on|so|which|that|not|gives' | head -3)"
    [ -z "$left" ] || no "$ch --lang ro --$what all: English left: $left"
  done
  # --help: every option's description translated, the usage line and the key help too.
  henv="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --help)"
  hro="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --help)"
  echo "$hro" | grep -q "^Utilizare: $ch \[OPȚIUNI\]" || no "$ch: --lang ro --help has no Romanian usage line"
  echo "$hro" | grep -q "^Taste în fereastră" || no "$ch: --lang ro --help has no Romanian key help"
  echo "$henv" | grep '^  -' | sed 's/  .*//; s/^ *//' > /tmp/lang_en.$$
  for line in $(echo "$henv" | grep -n '^  -' | cut -d: -f1); do
    e="$(echo "$henv" | sed -n "${line}p")"
    r="$(echo "$hro" | sed -n "${line}p")"
    [ "$e" != "$r" ] || no "$ch --help: not translated: $e"
    [ "$(echo "$e" | awk '{print $1}')" = "$(echo "$r" | awk '{print $1}')" ] || no "$ch --help: another option on line $line: $r"
  done
  # A mistake's one line in Romanian, the same exit status; English by default.
  err="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --lang ro --scene nu_exista 2>&1 >/dev/null)"; rc=$?
  [ $rc = 2 ] && echo "$err" | grep -q "^$ch: eroare: scenă necunoscută 'nu_exista' (permise: " || no "$ch --lang ro --scene nu_exista: exit $rc, $err"
  err="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=C "$exe" --scene nu_exista 2>&1 >/dev/null)"
  echo "$err" | grep -q "^$ch: error: unknown scene 'nu_exista' (allowed: " || no "$ch --scene nu_exista in English: $err"
  err="$(env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG=ro_RO.UTF-8 "$exe" --frames x 2>&1 >/dev/null)"; rc=$?
  [ $rc = 2 ] && [ "$err" = "$ch: eroare: număr de cadre greșit 'x' (permise: numere întregi 1..10000)" ] || no "$ch LANG=ro --frames x: exit $rc, $err"
  rm -f /tmp/lang_en.$$ /tmp/lang_ro.$$ /tmp/lang_out.$$
done
[ $fail = 0 ] && echo "every chapter's --list-scenes, --list-exercises, --list-params and --help in Romanian with --lang ro and LANG=ro_RO.UTF-8"
exit $fail
