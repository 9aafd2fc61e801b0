# SPDX-License-Identifier: GPL-3.0-or-later
# Every shipped model passes `cellclutch check`.
# usage: bash models_check.sh PATH_TO_cellclutch SOURCE_DIR
set -u
exe=$1
src=$2
status=0
count=0
for model in "$src"/models/*.yaml; do
    count=$((count + 1))
    if ! out=$("$exe" check "$model" 2>&1); then
        echo "FAIL: $model"
        echo "$out"
        status=1
    fi
done
[ "$count" -gt 0 ] || { echo "FAIL: no models in $src/models"; exit 1; }
echo "$count models checked"
exit $status
