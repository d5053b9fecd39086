#!/bin/sh
# profile.sh RT SCENEDIR [WxH] [SCENE...] - where build/rt's time goes, scene by scene (make bench-profile).
#
# Each scene is rendered once on one thread with POV-Ray's default antialiasing (+A0.3) under
# `perf record`; the samples of every function are summed into the categories below (self
# time: a function's own instructions, not those of what it calls). "shadow rays (incl.)" is
# the inclusive share of rt_shadow, traversal and intersection under it included, from the
# call graph; the other columns add up to 100%. RT should be built with frame pointers for
# that column (the make target builds build/bench/rt-prof so).
set -u
rt=$1; dir=$2; size=${3:-320x240}
[ $# -ge 3 ] && shift 3 || shift $#
w=${size%x*}; h=${size#*x}
if ! command -v perf > /dev/null 2>&1; then
    echo "profile: needs perf (apt-get install -y linux-perf)"; exit 1
fi
case $rt in /*) ;; *) rt=$(pwd)/$rt ;; esac
cd "$dir" || exit 1
scenes=${*:-$(ls *.pov | sed 's/\.pov$//')}
tmp=prof.$$
trap 'rm -f $tmp.data $tmp.flat $tmp.incl' EXIT
# category of a symbol (the shared object decides for libm, libz, libpng and the kernel)
cat > $tmp.awk <<'EOF'
function cat_of(dso, s) {
    if (dso ~ /libz|libpng|OpenEXR|Imath/ || s ~ /^rt_image_|^rt__png|^rt__exr|^pov_to_linear|^write_image/) return "image";
    if (dso ~ /kernel/) return "kernel";
    if (s ~ /pow|exp|log/ && dso ~ /libm/) return "pow/exp";
    if (dso ~ /libm/) return "libm other";
    if (s ~ /^rt__hit_sphere|^rt__near_surface|^rt__hit_tri|^rt__hit_planes|^rt__hit_user|^rt__hit_leaf|^rt__hit_ref|^rt__finish_hit|^rt__sum3|^rt__shear/) return "intersection";
    if (s ~ /^rt__hit_bounded|^rt__find|^rt__box|^rt__boxray|^rt__prepare|^rt_intersect|^rt_occluded/) return "traversal";
    if (s ~ /^rt_pigment|^rt__pigment|^rt__checker|^rt__pattern|^pattern_|^noise_|fmod|floor/) return "pigments";
    if (s ~ /^rt_shadow|^rt__any_hit/) return "shadow rays";
    if (s ~ /^rt__shade|^rt__direct|^rt__reflect|^rt__transmit|^rt__fresnel|^rt__metal|^rt__fade|^rt_trace|^rt_shade|^rt__closest_hit|^rt__miss|^rt__cross_interior|^rt__in_path|^rt__containers|^rt__record/) return "shading";
    if (s ~ /^rt_camera_ray|^rt_offset_origin|^rt_sample|^rt__aa_|^rt__camera|^rt__raygen|^rt_render|^rt_context|^work$/) return "camera/AA/set-up";
    if (s ~ /^rt__build|^rt__bin|^rt__split|^rt__collapse|^rt__prims|^rt__move|^rt__subtree|^rt__run|^rt_scene_|^rt__bnode|^rt__small|^rt__bounds|^rt__tri_/) return "BVH build";
    if (s ~ /^pov|^pv_|^lex|^expr|^parse|strto|^__strto|^____strto|^_IO_|getc|^__mem|^mem/) return "parse";
    return "other";
}
EOF
printf '%-24s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s | %6s\n' scene isect trav shade shadow pow pigm cam/AA image parse build other "shadow(incl.)"
for s in $scenes; do
    if ! perf record -q -F 2000 --call-graph fp -o $tmp.data "$rt" "+I$s.pov" "+O$tmp.png" "+W$w" "+H$h" +WT1 +A0.3 -J \
        > /dev/null 2>&1; then
        echo "$s: the render failed"; continue
    fi
    rm -f $tmp.png
    perf report -i $tmp.data --no-children --stdio --sort dso,symbol -g none 2> /dev/null | grep -E '^ +[0-9.]+%' > $tmp.flat
    perf report -i $tmp.data --children --stdio --sort symbol -g none 2> /dev/null | grep -E '^ +[0-9.]+%' > $tmp.incl
    cat $tmp.awk - > $tmp.prog <<'EOF2'
        { p = $1; sub("%", "", p); dso = $2; sym = $4
          c = cat_of(dso, sym); t[c] += p }
        END {
            sh = 0
            while ((getline l < incl) > 0) { split(l, f, " "); if (f[4] == "rt_shadow") { sh = f[1]; sub("%", "", sh) } }
            printf "%-24s %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% %5.1f%% | %5.1f%%\n", scene,
                t["intersection"], t["traversal"], t["shading"], t["shadow rays"], t["pow/exp"], t["pigments"],
                t["camera/AA/set-up"], t["image"], t["parse"], t["BVH build"],
                t["other"] + t["kernel"] + t["libm other"], sh
        }
EOF2
    awk -v scene="$s" -v incl="$tmp.incl" -f $tmp.prog $tmp.flat
done
rm -f $tmp.awk $tmp.prog
