#version 330 core
// Colour, with the two stipples the core profile removed, done as OpenGL 2.1 defines them.
in vec4 vColor;
noperspective in float vStippleDistance;

// glLineStipple(factor, pattern): fragment number s along the line (counted from 0 at the start
// of each GL_LINES segment, continuing along a strip or loop) is drawn when bit
// floor(s / factor) mod 16 of the pattern is 1; bit 0 (the lowest) comes first.
uniform bool uLineStipple;
uniform int uStippleFactor;
uniform int uStipplePattern;

// glPolygonStipple: a 32x32 bit mask in window coordinates; row y mod 32, bit x mod 32
// (unpacked on the CPU from the 128 bytes, bottom row first, most significant bit first).
uniform bool uPolygonStipple;
uniform int uPolygonRows[32];

out vec4 fragColor;

void main() {
  if (uLineStipple) {
    int s = int(floor(vStippleDistance));
    int bit = (s / uStippleFactor) % 16;
    if (((uStipplePattern >> bit) & 1) == 0) discard;
  }
  if (uPolygonStipple) {
    int row = uPolygonRows[int(gl_FragCoord.y) % 32];
    if (((row >> (int(gl_FragCoord.x) % 32)) & 1) == 0) discard;
  }
  fragColor = vColor;
}
