#!/bin/sh
# export_folder.sh EXE WORKDIR: --export-glut DIR/ writes one program per scene, each the same
# as the scene's own export; the folder is made when missing, as --screenshot DIR/ makes its own.
exe="$1"; dir="$2"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$exe" --scene all --export-glut "$dir/folder/" 2>/dev/null || { echo "--export-glut into a missing folder failed"; exit 1; }
scenes=$("$exe" --list-scenes | wc -l)
files=$(ls "$dir/folder" | wc -l)
[ "$scenes" -eq "$files" ] || { echo "$files programs for $scenes scenes"; exit 1; }
"$exe" --scene materials --export-glut "$dir/materials-alone.c" 2>/dev/null || exit 1
cmp "$dir/folder/materials.c" "$dir/materials-alone.c" && echo ok
