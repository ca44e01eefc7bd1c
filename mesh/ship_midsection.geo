// ship_midsection.geo: fluid region around the midship section of the 130,000 m3 LNG
// carrier of docs/reference-data.md section B: breadth B = 41.15 m, draft
// T = 11.0 m, bilge radius r = 2.5 m (about: the seed does not give it), water depth
// h = 14 m (3 m under the keel), radiation boundaries at x = -60 m, +60 m.  The bilges are
// circle arcs; Gmsh places the second-order (mid-side) nodes on the arcs.
// Section coordinates: x = Gmsh x, z = Gmsh y (up, still water z = 0).
// Make with:  gmsh -2 ship_midsection.geo -o ship_midsection.msh

B = 41.15;  T = 11.0;  r = 2.5;  h = 14.0;  XR = 60.0;
a = 1.0;                     // width of the near column and depth of the row under the keel

n_a = 2;                     // across the near column (0.5 m)
n_arc = 3;                   // per half bilge arc (0.65 m) and the lines facing it
n_top = 10;                  // ship side above the arc (0.85 m)
n_far = 32;  r_far = 1.04;   // free surface from the near column to XR: 0.6 .. 2.0 m
n_deep = 4;  r_deep = 1.0;   // from z = -T - a down to the bed (0.5 m)
n_mid = 40;  bump_mid = 0.5; // keel, refined towards both bilges

// Sixteen transfinite blocks of recombined 8-node quadrangles.  Around each rounded
// bilge an O-grid corner: the arc is split at its midpoint M, and the diagonal from M to
// the grid point Q = (+-(B/2 + a), -T - a) bounds two corner blocks; the rest are
// rectangles: per side a far column (x from +-(B/2 + a) to +-XR) and a near column,
// rows z in [-T + r, 0], [-T - a, -T + r], [-h, -T - a]; two blocks under the body.
// Elements grow geometrically away from the body and downward.

xa = B / 2 + a;   // the near column's outer line
za = -T + r;      // where the bilge arc starts on the body side
zb = -T - a;      // the row below the keel
c45 = Sqrt(0.5);

For s In {-1:1:2}
  o = 150 + 50 * s;   // ids o + k, o = 100 (x < 0) and 200 (x > 0)
  Point(o + 1) = {s * XR, 0, 0, 1};
  Point(o + 2) = {s * xa, 0, 0, 1};
  Point(o + 3) = {s * B / 2, 0, 0, 1};              // body at the waterline
  Point(o + 4) = {s * XR, za, 0, 1};
  Point(o + 5) = {s * xa, za, 0, 1};
  Point(o + 6) = {s * B / 2, za, 0, 1};             // arc start P1
  Point(o + 7) = {s * (B / 2 - r), za, 0, 1};       // arc centre
  Point(o + 8) = {s * (B / 2 - r + r * c45), za - r * c45, 0, 1}; // arc midpoint M
  Point(o + 9) = {s * (B / 2 - r), -T, 0, 1};       // arc end P2 on the keel
  Point(o + 10) = {s * XR, zb, 0, 1};
  Point(o + 11) = {s * xa, zb, 0, 1};               // Q
  Point(o + 12) = {s * (B / 2 - r), zb, 0, 1};
  Point(o + 13) = {s * XR, -h, 0, 1};
  Point(o + 14) = {s * xa, -h, 0, 1};
  Point(o + 15) = {s * (B / 2 - r), -h, 0, 1};
  // horizontal curves run away from the body, vertical ones downward
  Line(o + 21) = {o + 3, o + 2};     // free surface, near
  Line(o + 22) = {o + 2, o + 1};     // free surface, far
  Line(o + 23) = {o + 6, o + 5};
  Line(o + 24) = {o + 5, o + 4};
  Line(o + 25) = {o + 11, o + 10};
  Line(o + 26) = {o + 14, o + 13};   // bed, far
  Line(o + 27) = {o + 15, o + 14};   // bed, near
  Line(o + 28) = {o + 12, o + 11};
  Line(o + 31) = {o + 1, o + 4};     // radiation boundary, top
  Line(o + 32) = {o + 2, o + 5};
  Line(o + 33) = {o + 3, o + 6};     // body side
  Line(o + 34) = {o + 4, o + 10};    // radiation boundary, middle
  Line(o + 35) = {o + 5, o + 11};
  Line(o + 36) = {o + 10, o + 13};   // radiation boundary, deep
  Line(o + 37) = {o + 11, o + 14};
  Line(o + 38) = {o + 12, o + 15};
  Line(o + 39) = {o + 9, o + 12};
  Circle(o + 41) = {o + 6, o + 7, o + 8};  // bilge, upper half
  Circle(o + 42) = {o + 8, o + 7, o + 9};  // bilge, lower half
  Line(o + 43) = {o + 8, o + 11};          // diagonal M -> Q
  Transfinite Curve {o + 21, o + 23, o + 43, o + 39} = n_a + 1;
  Transfinite Curve {o + 22, o + 24, o + 25, o + 26} = n_far + 1 Using Progression r_far;
  Transfinite Curve {o + 31, o + 32, o + 33} = n_top + 1;
  Transfinite Curve {o + 41, o + 42, o + 34, o + 35, o + 28, o + 27} = n_arc + 1;
  Transfinite Curve {o + 36, o + 37, o + 38} = n_deep + 1 Using Progression r_deep;
  // counter-clockwise loops in (x, y) on the side x < 0; reversed on the mirrored side so
  // that every element comes out counter-clockwise (positive det J)
  If (s < 0)
    Curve Loop(o + 1) = {-(o + 24), -(o + 32), o + 22, o + 31};
    Curve Loop(o + 2) = {-(o + 23), -(o + 33), o + 21, o + 32};
    Curve Loop(o + 3) = {-(o + 25), -(o + 35), o + 24, o + 34};
    Curve Loop(o + 4) = {-(o + 43), -(o + 41), o + 23, o + 35};
    Curve Loop(o + 5) = {-(o + 28), -(o + 39), -(o + 42), o + 43};
    Curve Loop(o + 6) = {-(o + 26), -(o + 37), o + 25, o + 36};
    Curve Loop(o + 7) = {-(o + 27), -(o + 38), o + 28, o + 37};
  Else
    Curve Loop(o + 1) = {-(o + 31), -(o + 22), o + 32, o + 24};
    Curve Loop(o + 2) = {-(o + 32), -(o + 21), o + 33, o + 23};
    Curve Loop(o + 3) = {-(o + 34), -(o + 24), o + 35, o + 25};
    Curve Loop(o + 4) = {-(o + 35), -(o + 23), o + 41, o + 43};
    Curve Loop(o + 5) = {-(o + 43), o + 42, o + 39, o + 28};
    Curve Loop(o + 6) = {-(o + 36), -(o + 25), o + 37, o + 26};
    Curve Loop(o + 7) = {-(o + 37), -(o + 28), o + 38, o + 27};
  EndIf
  For k In {1:7}
    Plane Surface(o + k) = {o + k};
  EndFor
EndFor
Line(301) = {109, 209};  // keel
Line(302) = {112, 212};
Line(303) = {115, 215};  // bed under the body
Transfinite Curve {301, 302, 303} = n_mid + 1 Using Bump bump_mid;
Curve Loop(301) = {302, -239, -301, 139};
Curve Loop(302) = {303, -238, -302, 138};
Plane Surface(301) = {301};
Plane Surface(302) = {302};

fluid[] = {101:107, 201:207, 301, 302};
Transfinite Surface {fluid[]};
Recombine Surface {fluid[]};

Physical Curve("free_surface") = {121, 122, 221, 222};
Physical Curve("body") = {133, 141, 142, 301, 242, 241, 233};
Physical Curve("bed") = {126, 127, 303, 227, 226};
Physical Curve("radiation_left") = {131, 134, 136};
Physical Curve("radiation_right") = {231, 234, 236};
Physical Surface("fluid") = {fluid[]};

Mesh.MshFileVersion = 2.2;
Mesh.Binary = 0;
Mesh.ElementOrder = 2;
Mesh.SecondOrderIncomplete = 1;  // 8-node serendipity quadrangles (type 16)
Mesh.RecombineAll = 1;
