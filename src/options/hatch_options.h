#pragma once
// Options of pen-and-ink hatching (pen-and-ink paper §3). The paper gives no numbers; the
// defaults below are inkline's, chosen on the triceratops at 640×480 (docs/pipeline.md).
#include <cstddef>
#include <cstdint>

namespace inkline {

/// The tone image (pen-and-ink paper §3(2)): how the model is lit and shaded.
struct ToneOptions {
  /// Tone = 255 · (ambient + (1 − ambient) · max(0, n·l) · lit): the paper's "rendering the
  /// models" with a plain Lambert term; 0 gives black shadows.
  double ambient = 0.0;          // [0, 1]
  bool shadows = true;           // cast shadows (shadow map)
  int shadow_map_px = 2048;      // side of the square shadow map [px]
  /// Faces within this dihedral angle share smooth vertex normals; sharper edges stay creased.
  double smooth_angle_deg = 60.0;
};

/// How a stroke being born or dying is drawn (§4: "we represent these strokes by changing
/// their thickness"): thinner (the paper's; the ink stays black, so a print or a plotter's
/// single pen shows it as a finer line), lighter (stroke opacity: smoother to the eye on
/// screen, but grey ink), or not at all.
enum class HatchFade : uint8_t { Width, Opacity, Off };

struct HatchOptions {
  bool enabled = false;                 // --hatch
  ToneOptions tone;                     // tone image: ambient, shadow map

  /// The paper's density parameter: small → strokes spread sparsely, large → densely packed.
  /// Placement credits each stroke with 255 · pen width / min(density, 1) of ink per px of
  /// length (stroke_ink): from 1 up that is the ink the pen really lays down, so the blurred
  /// strokes match the tone and more density cannot add strokes without darkening the
  /// picture past the tone (tone_error is flat from 1 up); below 1 the picture gets sparser
  /// and lighter. For more, shorter strokes at the same tone lower `steps`.
  double density = 1.0;                 // [1]
  /// Strokes (total distance moved by the search point) shorter than this are dropped.
  double min_length_px = 4.0;           // [output px]
  /// Steps of 1 px taken from the centre point along the direction image, each way.
  int steps = 10;
  /// Generation stops when the largest value of the difference image is below this.
  double tolerance = 24.0;              // [tone levels, 0–255]
  /// The overdraw check: a stroke ends where the subtract image (difference − blurred stroke)
  /// falls below −overdraw (the illustration would get this much darker than the tone).
  /// 48: on the triceratops 32 leaves it too light (tone_error 30.8), 64 over-inks a
  /// uniform grey plane.
  double overdraw = 48.0;               // [tone levels, 0–255]
  /// Blur profile: a tent across the virtual stroke of half-width stroke_ink / (255 − tone)
  /// (the spacing at which parallel strokes match the tone) and peak stroke_ink / half-width,
  /// so dark → narrow and dark, bright → wide and faint; its half-width is kept within
  /// [blur_black_px, max_blur_px] (narrower aliases on the pixel grid).
  double blur_black_px = 3.0;           // [output px]
  double max_blur_px = 24.0;            // [output px], cap for nearly white tones
  /// Pixels closer to an accepted stroke than this fraction of its matching spacing
  /// (stroke_ink / (255 − tone)) lose their priority (§3(3): "a point located near to
  /// existing strokes gets a small priority").
  double near_fraction = 0.5;           // [1]
  /// Amplitude of the seeded displacement of the inner Bézier control points (§3(4)).
  double wiggle_px = 1.0;               // [output px]
  double pen_width_px = 1.0;            // [output px] (the paper's: "a stroke has a width of one pixel", §4)
  /// A stroke carried over from the previous frame is dropped when its length changes by
  /// more than this fraction (§4 iv).
  double max_length_change = 0.5;       // [1]
  size_t max_strokes = 1000000;         // safety cap

  // Across the frames of an animation (§4, with coherence on; hatch/carry_strokes.h). The
  // paper gives no numbers: a stroke lives at least min_lifetime frames, plus up to
  // lifetime_spread more drawn from its seed, so that few strokes die in one frame (with
  // 24 + [0, 24): about 3 % a frame) and the tone is renewed over about two seconds at 24
  // frames/s; it fades in over its first fade_frames frames and out over its last, and
  // placement credits it with the ink it is drawn with. On the triceratops turntable
  // (docs/accuracy.md, "Hatching across frames") 1 frame raises the tone error 0.5 % over
  // placing every frame anew, 2 frames 3 %, 3 frames 5 % (before the crediting: 5, 13, 21 %);
  // 1 (half width, born and dying) fades least visibly and carries most.
  int min_lifetime = 24;                // [frames]
  int lifetime_spread = 24;             // [frames]
  int fade_frames = 1;                  // [frames], 0: no fading
  /// A run that starts at the timeline's first frame first renders this many frames before
  /// it, unwritten, posed as the animation runs backwards from it (render_command), so that
  /// the strokes list has settled somewhat when the first frame is drawn: placed from
  /// nothing, strokes are cut and replaced over the first frames as the lines slide over
  /// them. On the triceratops turntable (docs/accuracy.md, "Pre-roll") frame 2 keeps 0.53 of
  /// its strokes instead of 0.40, the mean 0.735 instead of 0.701; 8 frames carried 0.740
  /// but left the sphere under a turning light more than 10 % off its tone in 6 frames.
  int preroll_frames = 4;               // [frames]
  HatchFade fade = HatchFade::Width;
  /// Hysteresis for the strokes carried over (§4 iii–iv hold them to the rules of new ones;
  /// a stroke placed at the edge of what the rules allow would then die at the least move):
  /// a carried stroke is crowded out only nearer to a placed one than this share of the
  /// nearness distance, and its overdraw check allows this multiple of `overdraw`. (0.3 with
  /// carry_tone_share 1.5 below; 0.5 carried as much with it, 0.690 against 0.701 of the
  /// turntable's strokes, the difference within the frame-to-frame spread.)
  double carry_near_share = 0.3;        // [1]
  double carry_overdraw_share = 1.5;    // [1]
  /// A carried stroke walks from its centre at most as far as it reached the frame before plus
  /// this, each way, so that its ends move with the surface instead of jumping a step, and a
  /// stroke cut short grows back slowly. On the triceratops turntable (carried share / strokes
  /// in frame 20, from 373): 0: 71.5 % / 635 (strokes only shrink, and more are added), 0.05:
  /// 70.7 % / 579, 0.1: 69.0 % / 531, 0.25: 64.6 % / 472, a whole step: 51.6 % / 400.
  double carry_growth_px = 0.05;        // [px a frame]
  /// It is placed again only where the difference at its centre is at least this share of
  /// `tolerance` (1 is the rule of new strokes). Where the tone is met already, as when the
  /// light turns away, it goes. With 1, a sphere under a turning light kept strokes where the
  /// light had left: its tone error was 10–16 % above placing each frame anew in 16 of 20
  /// frames. With 1.5 every frame of the four cases of docs/accuracy.md ("Hatching across
  /// frames") is within 10 % of placing it anew, and the carried share is 0.002–0.024 lower.
  double carry_tone_share = 1.5;        // [1]
  /// Whether hatch_frame measures the tone error (compare_tone, about 5 ms a 640×480 frame):
  /// a figure of --stats only, so the program leaves it out when no stats file is written.
  bool measure_tone_error = true;
};

}  // namespace inkline
