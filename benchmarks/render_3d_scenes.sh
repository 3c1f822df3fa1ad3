#!/bin/sh
# Coarse runs of the paper's 3D swimmers in fluid (prm/paper/fig10_plate_
# undulation.prm, fig12_jellyfish_bell.prm, fig15_ephyra_radial_azimuthal.prm,
# fig15_ephyra_radial_only.prm)
# and their ParaView pictures in doc/figures (doc/rendering.md):
#   plate:  grid 128 x 128 x 32 (h = 0.0219; the paper's 256 x 256 x 64),
#           the paper's solid 84 x 3 x 21, to t = 1 (one stroke);
#   bell:   h = 1/20 (the file's 1/40), 3 refinements, 2 layers, to t = 2
#           (one period; the file runs 5);
#   ephyra, ephyra-radial: h = 1/20, 1 refinement, to t = 2 (one period).
# Usage: benchmarks/render_3d_scenes.sh WORKDIR [plate] [bell] [ephyra] [ephyra-radial]
#   (all four by default; FDAS=binary, default build/fdas; RENDER_ONLY=1
#   renders existing runs again, RUN_ONLY=1 only runs). The runs took 5.9, 3.1
#   and 2.5 CPU minutes, the radial-only ephyra 163 s wall on the shared
#   machine (doc/rendering.md).
set -e
cd "$(dirname "$0")/.."
WORK=${1:?usage: benchmarks/render_3d_scenes.sh WORKDIR [plate] [bell] [ephyra] [ephyra-radial]}
shift
[ $# -gt 0 ] || set -- plate bell ephyra ephyra-radial
FDAS=${FDAS:-build/fdas}
R="render scripts/render_3d_swimmer.py"
FIG=doc/figures
# The solid at every statistics step: 'visualization' writes one interval
# after its previous file, 'fluid visualization' at multiples of its own, so
# only this gives every fluid snapshot its solid at the same time.
SOLID_EVERY_STEP="subsection Postprocess
  subsection visualization
    set Interval = 0
  end
end"

render() {
  [ -n "$RUN_ONLY" ] || scripts/xvfb-pvpython "$@"
}

run() {  # NAME PRM OVERRIDES: the scene with the overrides appended
  mkdir -p "$WORK/$1"
  { cat "$2"; echo "# ---- benchmarks/render_3d_scenes.sh ----"
    echo "subsection Output"; echo "  set Directory = $WORK/$1/out"; echo "end"
    printf '%s\n' "$3"; } > "$WORK/$1/$1.prm"
  [ -n "$RENDER_ONLY" ] || "$FDAS" "$WORK/$1/$1.prm" > "$WORK/$1/run.log"
}

ephyra() {  # NAME PRM PNG: the ephyra's coarse run and its four panels
  run "$1" "$2" "set End time = 2
$SOLID_EVERY_STEP
subsection Solid
  subsection Geometry
    subsection ephyra
      set Global refinements = 1
    end
  end
end
subsection Fluid
  subsection Grid
    set Cells along x = 50
  end
end"
  $R --output-dir "$WORK/$1/out" --scene ephyra --layout 3d \
    --time 0.5,1,1.5,2 --columns 2 --edges --size 700x450 --png "$FIG/$3"
}

for scene in "$@"; do
  case $scene in
  plate)
    run plate prm/paper/fig10_plate_undulation.prm "set End time = 1
subsection Fluid
  subsection Grid
    set Cells along x = 128
  end
end
subsection Postprocess
  subsection fluid visualization
    set Fields          = vorticity, vorticity magnitude, lambda ci
    set Output interval = 0.25
  end
end"
    $R --output-dir "$WORK/plate/out" --scene plate --time 0.26,1 --iso 4 \
      --size 800x600 --png $FIG/fig10_plate_undulation_coarse.png ;;
  bell)
    run bell prm/paper/fig12_jellyfish_bell.prm "set End time = 2
$SOLID_EVERY_STEP
subsection Solid
  subsection Geometry
    subsection bell
      set Global refinements     = 3
      set Cells across thickness = 2
    end
  end
end
subsection Fluid
  subsection Grid
    set Cells along x = 50
  end
end"
    $R --output-dir "$WORK/bell/out" --scene bell --time 0.5,1 --edges \
      --size 800x600 --png $FIG/fig12_jellyfish_bell_coarse.png
    $R --output-dir "$WORK/bell/out" --scene bell --layout slice \
      --time 0.25,0.5,0.75,1,1.25,1.5,1.75,2 --columns 4 --glyphs 2 \
      --size 400x400 --png $FIG/fig12_jellyfish_bell_coarse_sections.png ;;
  ephyra)
    ephyra ephyra prm/paper/fig15_ephyra_radial_azimuthal.prm \
      fig15_ephyra_radial_azimuthal_coarse.png ;;
  ephyra-radial)
    ephyra ephyra-radial prm/paper/fig15_ephyra_radial_only.prm \
      fig15_ephyra_radial_only_coarse.png ;;
  *) echo "render_3d_scenes.sh: unknown scene '$scene' (plate, bell, ephyra, ephyra-radial)"
     exit 1 ;;
  esac
done
