// flume_pontoon.geo: fluid region around the wave-flume pontoon of
// docs/reference-data.md section A (Sannasiraj, Sundar & Sundaravadivelu 1998):
// breadth B = 0.40 m, draft T = 0.10 m, water depth h = 2.35 m, radiation boundaries at
// x = -XR, +XR.  Section coordinates: x = Gmsh x, z = Gmsh y (up, still water z = 0).
// Make with:  gmsh -2 flume_pontoon.geo -o flume_pontoon.msh
//
// Five transfinite blocks of recombined 8-node quadrangles: on each side of the body a
// top block (z in [-T, 0]) and a deep block (z in [-h, -T]), and one block under the body.
// Elements grow geometrically away from the body (free surface: about 0.017 m at the
// body corner to 0.04 m at the radiation boundary; the shortest wave of interest is
// about 0.39 m at 2 Hz) and downward from the keel.

B = 0.40;  T = 0.10;  h = 2.35;  XR = 1.5;

n_top = 6;                   // elements over the draft (0.0167 m)
n_far = 49;  r_far = 1.0181; // free surface from the body to XR: 0.017 .. 0.040 m
n_deep = 28; r_deep = 1.1;   // from the keel down to the bed: 0.016 .. 0.21 m
n_mid = 20;  bump_mid = 0.5; // under the body, refined towards both corners

// Each side s = -1 (seaward, x < 0) and s = +1 (lee): ids o + k with o = 100, 200.
For s In {-1:1:2}
  o = 150 + 50 * s;
  Point(o + 1) = {s * XR, 0, 0, 1};     // free surface at the radiation boundary
  Point(o + 2) = {s * B / 2, 0, 0, 1};  // body at the waterline
  Point(o + 3) = {s * XR, -T, 0, 1};
  Point(o + 4) = {s * B / 2, -T, 0, 1}; // body corner (bilge)
  Point(o + 5) = {s * XR, -h, 0, 1};
  Point(o + 6) = {s * B / 2, -h, 0, 1};
  // horizontal curves run away from the body, vertical ones downward
  Line(o + 21) = {o + 2, o + 1};  // free surface
  Line(o + 22) = {o + 4, o + 3};
  Line(o + 23) = {o + 6, o + 5};  // bed
  Line(o + 31) = {o + 1, o + 3};  // radiation boundary, top part
  Line(o + 32) = {o + 2, o + 4};  // body side
  Line(o + 33) = {o + 3, o + 5};  // radiation boundary, deep part
  Line(o + 34) = {o + 4, o + 6};
  Transfinite Curve {o + 21, o + 22, o + 23} = n_far + 1 Using Progression r_far;
  Transfinite Curve {o + 31, o + 32} = n_top + 1;
  Transfinite Curve {o + 33, o + 34} = n_deep + 1 Using Progression r_deep;
  // counter-clockwise loops in (x, y): mirrored loops are reversed so that every
  // element comes out counter-clockwise (positive det J)
  If (s < 0)
    Curve Loop(o + 1) = {-(o + 22), -(o + 32), o + 21, o + 31};
    Curve Loop(o + 2) = {-(o + 23), -(o + 34), o + 22, o + 33};
  Else
    Curve Loop(o + 1) = {-(o + 31), -(o + 21), o + 32, o + 22};
    Curve Loop(o + 2) = {-(o + 33), -(o + 22), o + 34, o + 23};
  EndIf
  Plane Surface(o + 1) = {o + 1};
  Plane Surface(o + 2) = {o + 2};
EndFor
Line(301) = {104, 204};  // body bottom
Line(302) = {106, 206};  // bed under the body
Transfinite Curve {301, 302} = n_mid + 1 Using Bump bump_mid;
Curve Loop(301) = {302, -234, -301, 134};
Plane Surface(301) = {301};

fluid[] = {101, 102, 201, 202, 301};
Transfinite Surface {fluid[]};
Recombine Surface {fluid[]};

Physical Curve("free_surface") = {121, 221};
Physical Curve("body") = {132, 301, 232};
Physical Curve("bed") = {123, 302, 223};
Physical Curve("radiation_left") = {131, 133};
Physical Curve("radiation_right") = {231, 233};
Physical Surface("fluid") = {fluid[]};

Mesh.MshFileVersion = 2.2;
Mesh.Binary = 0;
Mesh.ElementOrder = 2;
Mesh.SecondOrderIncomplete = 1;  // 8-node serendipity quadrangles (type 16)
Mesh.RecombineAll = 1;
