/**
 * @file tsGeometryAwareNRoSy.h
 * @brief Automatic geometry-aware N-RoSy fields with singularity clustering
 * (thesis 3.4). VTK-free C++17 on Eigen, header-only.
 *
 * Pipeline:
 *  1. Curvature (tsCurvatureTensor.h, Meyer et al.; averaged over two
 *     vertex rings, CurvatureTensorSmoothing, step 11). Vertices with the
 *     largest rho covering StrongAreaFraction (35%) of the area are "strong";
 *     the strong cylindrical ones (pi/8 <= |phi| <= 3pi/8) are hard
 *     constraints: the maximum direction theta where phi > 0, the minimum
 *     direction theta + pi/2 where phi < 0 (Fig. 3.10).
 *  2. A target curvature K-bar. The holonomy H_t of every triangle (the
 *     discrete Gauss curvature of the transport of tsNRoSy.h) is smoothed by
 *     CurvatureSmoothing sum-preserving diffusion steps over the triangle
 *     adjacency. The transport angles are corrected by the least-norm edge
 *     angles c = d^T (d d^T)^{-1} (K-bar - H) (d: triangle-edge incidence;
 *     d d^T is the dual-graph Laplacian, solved by SimplicialLDLT with one
 *     triangle pinned), so that every triangle's holonomy becomes K-bar_t:
 *     fields relaxed with this connection behave as if the surface had the
 *     Gauss curvature K-bar (the role of Ray et al.'s solver in the thesis).
 *     The initial field is the relaxation (tsNRoSyRelaxation.h) with the
 *     constraints of 1 under this connection. Indices are always measured
 *     with the true transport (tsNRoSySingularities.h), so they sum to chi.
 *  3. Singularity graph: a geodesic Voronoi diagram of the singular
 *     triangles (multi-source Dijkstra over the triangle adjacency, centroid
 *     distances); its dual edges, with length d(a) + |c_t c_o| + d(b) over
 *     the closest pair of Voronoi-neighbour triangles (the minimum edge is
 *     the minimum pairwise dual-graph distance: every distance here is this
 *     geodesic approximation, an upper bound of the true geodesic one).
 *     Edges are collapsed shortest first while one is shorter than d_sing
 *     (default 0.1 x the bounding-box diagonal): the merged node carries the
 *     index sum and sits on the path between the two, at the fraction
 *     |K(p1)| / (|K(p0)| + |K(p1)|) from p0. A merged node of index 0 (a
 *     cancelled pair) leaves the graph: kept, it hid its neighbours'
 *     closeness (they were no Voronoi neighbours), which is why the bunny
 *     and the cow used to keep pairs closer than d_sing.
 *  4. K-bar is 2 pi k / N at every node and 0 elsewhere; the field is
 *     re-solved under that connection in R = {p : d(p, V_collapse) < d_sing}
 *     with the field fixed outside and the directional constraints ignored
 *     (as in the thesis). A vertex-based field is linear in each triangle,
 *     so a node of order |k| > 1 is realised on a disk of 1 + |k|/3 vertex
 *     rings fixed to a sampled singular element (ResolveAroundNodes); its
 *     |k| first-order zeros lie within the disk.
 *  5. Rounds: the singularities of the new field are clustered
 *     (ClusterSingularities: singular triangles sharing a vertex or closer
 *     than ClusterLinkage mean edge lengths are one singularity; a cluster
 *     of index 0 is a tight opposite pair) and steps 3-4 repeat on the
 *     clusters (a tight pair is re-solved with K-bar 0) until no two are
 *     closer than d_sing, at most MaximumRounds times.
 *  6. Alignment (AdaptiveAlignment). Thesis 3.4 wants the field aligned
 *     with the principal directions of the strongly curved cylindrical
 *     regions and singular only at the nodes of the collapsed graph; its
 *     re-solve ignores the constraints in R, which on the bunny and the
 *     cow (R = 90-95% of the surface) left 14-22 degrees of deviation. R is
 *     re-solved with the constraints of 1 soft (AlignmentWeight) except
 *     within NodeClearance x d_sing of a node, the higher-order disks kept
 *     as they are; where that breaks the layout (a tight opposite pair, or
 *     two singularities closer than d_sing) the tight pairs are cancelled
 *     with the topology editor (CancelTightPairs), the weights within
 *     AlignmentRelease x d_sing of the offending singularities are
 *     quartered (dropped below AlignmentWeight / 64), and R is solved again,
 *     at most AlignmentIterations times; when nothing is left to release
 *     there, one more collapse + re-solve round (steps 3-4, at most
 *     AlignmentRounds) runs on the clusters of that field. A first pass
 *     asks for the distance criterion everywhere, a second one only where
 *     the rounds met it. Without a result the uniform weight is halved
 *     from AlignmentWeight to AlignmentWeight / 64 as before.
 *  7. Cones (KeepConeHolonomy, ConeFallback): if two singularities are
 *     still closer than d_sing, steps 3-6 run again with the triangles of
 *     large holonomy kept in K-bar (see there), in the rounds, then in the
 *     rounds and the alignment.
 *  8. Optional: a global re-solve with soft constraints when the rounds
 *     miss the criteria (GlobalFallback, off), and the cancellation of
 *     close opposite pairs with the topology editor (CancelClosePairs, off).
 *     Then the swarms (SmoothOppositePairs, on): opposite first-order
 *     singular triangles closer than the linkage, which the clusters of 5
 *     hide, are cancelled by Laplacian smoothing under the true transport
 *     (the diffused holonomy's connection since step 13) in small regions
 *     around them (thesis 3.3.2), each region kept only
 *     where it cancels and keeps the clusters, their distance and the
 *     alignment (SmoothOppositeSingularityPairs). Where they come from
 *     (measured): the initial field's pairs sit on hard constraints that
 *     disagree after transport (cow N = 4: 238 of 414 singular triangles
 *     have an edge whose two constraints differ by more than pi / 2 in
 *     representation space); the rounds' pairs on edges where the K-bar
 *     connection turns by N |c_e| > pi against the true transport (cow
 *     N = 6: 519 edges; 364 of the 407 singular triangles touch an edge
 *     with N |c_e| > pi / 2); the alignment doubles them (soft constraints
 *     of weight 1 that disagree; cow N = 4: 403 pairs after the rounds, 879
 *     after the alignment).
 *  9. Swarm collapse (SwarmRounds, CollapseSwarms). Most pairs step 8 keeps
 *     are swarms inside a single-linkage cluster whose cancellation splits
 *     it into same-sign singularities closer than d_sing (fandisk N = 4: a
 *     cluster of index 2 becomes two +1/4 singularities 0.39 apart, d_sing
 *     0.76), which step 8 refuses. Each iteration runs step 8 without the
 *     distance criterion, then the collapse rounds of steps 3-5 on the
 *     clusters of that field (the thesis' merge of singularities closer
 *     than d_sing: the exposed ones become one higher-order node, a disk),
 *     then step 8 again; the regions step 8 changed are tried all together,
 *     else one connected region at a time, and a result is kept only with
 *     fewer opposite pairs, every criterion of step 8 (clusters fewer than
 *     the initial singular triangles, none closer than d_sing, steps 8-9
 *     together within PairSmoothingDeviation) and a mean deviation below
 *     SwarmDeviation (10 degrees); the first iteration that is not kept
 *     ends the step (at most 3). Measured (pairs after step 8 -> after
 *     step 9): bunny N = 4 / 6: 2 -> 0 / 110 -> 2, fandisk 11 -> 0 /
 *     15 -> 9, rocker-arm N = 4: 4 -> 0, cow 356 -> 284 / 1995 -> 1387;
 *     rocker-arm N = 6 (23) is unchanged: no region of step 8 cancels
 *     there without the distance criterion either. On the cow the collapse
 *     re-solves under the K-bar connection (constraints off in R, as in
 *     the rounds) make new pairs and raise the deviation (all regions
 *     together: 14 degrees, 356 -> 643 pairs), so only single regions are
 *     kept; soft constraints (AlignmentWeight) in these re-solves did no
 *     better (14.2 degrees, 489 pairs) and are not used.
 * 10. Where the cow's remaining pairs are (measured on the final fields,
 *     defaults): not between the clusters but inside the higher-order ones.
 *     N = 4: 144 of the 188 singular triangles are in an opposite pair, 128
 *     of them in 5 clusters of index -8, -3, +3, +4, -4 (quarters) at the
 *     head between horns and ears (index -2: 77 triangles, all paired), the
 *     muzzle, the tail and under the belly; N = 6: 348 of 393, most in
 *     clusters of index +-5 / +-6 (sixths). Under the K-bar connection of
 *     the final clusters 662 (N = 4) / 1341 (N = 6) of the 8280 edges have
 *     N |c_e| > pi / 2, 151 / 528 more than pi (a point node of index k
 *     puts N |2 pi k / N - H| through the few edges around it, up to
 *     N |c_e| = 17 there); 81 / 268 paired triangles touch such an edge.
 *     One cause is step 4's sampled element r^|k| e^{i k alpha} of a disk:
 *     a ring of m edges sees a turn of 2 pi |k| / m per edge, more than pi
 *     (wrapped with the wrong sign) on every inner ring with m < 2 |k|, so
 *     the disk holds zeros of both signs (sphere, two nodes of index 4/4:
 *     16 singular triangles, 24 opposite pairs; 6/6 for N = 6: 54 pairs).
 *     SpreadDiskZeros (off) realises such a node (|k| >= 3) as |k| same-sign
 *     zeros on a spiral in a disk one ring wider (SpiralDiskElement; sphere:
 *     8 triangles, 0 pairs / 12 pairs). It does not help the shared meshes
 *     as a default: downstream the rounds, the alignment and steps 8-9 move
 *     the pairs around (cow N = 6: 1387 -> 596 pairs, criteria kept; cow
 *     N = 4: 284 -> 183 but 11.1 degrees of deviation, missing the 10 of
 *     the criterion; bunny N = 6: 2 -> 1 but a tight pair, distance 0;
 *     fandisk N = 6: 9 -> 46; see the README table). A
 *     circle of zeros instead of the spiral either aliases (radius below
 *     |k| / 3 edges) or splits into several clusters (above); a disk one
 *     ring smaller for the spiral leaves the zeros outside it. Also
 *     measured and not kept: Laplacian re-solves under the true transport
 *     (thesis 3.3.2) of every higher-order cluster with its members
 *     dilated by 0-3 rings, the constraints off or soft (weight 0.01-0.3),
 *     kept one cluster at a time only with fewer pairs and the criteria:
 *     at best 284 -> 260 pairs on the cow N = 4 (the head cluster alone
 *     goes to 104 pairs but splits into singularities closer than d_sing
 *     and raises the deviation to 11.5-14 degrees; with the constraints
 *     soft the true transport makes them disagree: more pairs); cones of
 *     KeepConeHolonomy at lower thresholds (N |H_t| > 0.5-1.5 in the rounds
 *     and the alignment) leave 367-865 pairs (cow N = 4).
 * 11. Smoothed curvature tensors (CurvatureTensorSmoothing, 2). Sources (1)
 *     and (3) of step 8 are the raw per-vertex tensors of Meyer et al.,
 *     noisy on these coarse meshes: edges between two constrained vertices
 *     whose constraints differ by more than pi / 2 in representation space
 *     (N = 4): cow 718 of 2249, fandisk 1551 of 4225. Step 1 takes rho, phi,
 *     theta (eq. 3.17), hence the strong vertices, the classification and
 *     the directions, from the tensors averaged over two area-weighted
 *     one-ring passes (SmoothCurvature: the traceless part is a 2-RoSy
 *     transported with the connection; Hertzmann-Zorin, Cohen-Steiner-Morvan
 *     average the tensor over a disk): cow 135 of 3127, fandisk 32 of 5376;
 *     the initial field has 2-20x fewer singular triangles (cow N = 4: 414
 *     -> 154, fandisk 706 -> 34). The merge weights of step 3 keep the raw
 *     angle defect. Measured, smoothing 0 -> 2 (opposite pairs of the final
 *     field, singular triangles of the initial one, clusters of the final
 *     one, MeanDeviation in degrees; then RawMeanDeviation and in brackets
 *     RawConstraintDeviation at 2):
 *       mesh       N  pairs        init        clusters  deviation  raw dirs
 *       sphere     4  0 -> 0       8 -> 8      7 -> 6    0.0 -> 0.0 0.0 (0.0)
 *       sphere     6  0 -> 0       12 -> 12    12 -> 11  0.0 -> 0.0 0.0 (0.0)
 *       bumpy      4  0 -> 0       56 -> 56    38 -> 38  2.6 -> 2.3 5.2 (3.8)
 *       bumpy      6  0 -> 0       60 -> 60    6 -> 28   2.6 -> 3.8 5.4 (3.8)
 *       bunny      4  0 -> 0       274 -> 72   26 -> 19  8.6 -> 5.6 11.9 (9.4)
 *       bunny      6  2 -> 2       392 -> 122  29 -> 28  9.6 -> 5.1 10.2 (8.6)
 *       cow        4  284 -> 93    414 -> 154  22 -> 22  9.7 -> 6.6 15.3 (13.3)
 *       cow        6  1387 -> 314  563 -> 263  28 -> 26  9.2 -> 8.0 13.2 (11.4)
 *       fandisk    4  0 -> 0       706 -> 34   19 -> 22  6.7 -> 0.8 13.8 (13.6)
 *       fandisk    6  9 -> 58      730 -> 73   34 -> 23  6.2 -> 2.4 11.2 (10.7)
 *       torus      4  0 -> 0       0 -> 0      0 -> 0    0.0 -> 0.0 0.3 (0.3)
 *       torus      6  0 -> 0       0 -> 0      0 -> 0    0.0 -> 0.0 0.3 (0.3)
 *       rocker-arm 4  0 -> 1       142 -> 44   18 -> 15  7.7 -> 1.4 9.5 (8.9)
 *       rocker-arm 6  23 -> 5      296 -> 76   23 -> 22  7.8 -> 2.4 8.9 (8.2)
 *       eight      4  0 -> 0       18 -> 8     8 -> 6    0.7 -> 0.0 7.6 (7.6)
 *       eight      6  0 -> 0       138 -> 12   13 -> 10  3.5 -> 0.0 7.3 (7.3)
 *     In all 1705 -> 473 pairs, every criterion kept (index sum, fewer
 *     clusters than the initial singular triangles, none closer than d_sing,
 *     deviation under 10 degrees); the 16 cases run in 20 s instead of 53
 *     (fewer initial singularities to collapse); fandisk N = 6 and
 *     rocker-arm N = 4 have more pairs, bumpy N = 6 and fandisk N = 4 more
 *     clusters. MeanDeviation is against the smoothed directions (at most
 *     8.0 degrees, cow N = 6); against the raw ones at the same vertices
 *     (RawMeanDeviation, the maximum or minimum direction as the constraint)
 *     it is 0-15.3 degrees, above 10 on the bunny, the cow and fandisk, where
 *     the smoothed constraints themselves are 8.6-13.6 degrees from the raw
 *     ones (RawConstraintDeviation, the deviation of the hard-constrained
 *     initial field): the field adds at most 2.6 degrees to what the
 *     smoothing moved (on a noisy torus, tsCurvatureTensor.h's test, the
 *     smoothed directions are 9 degrees from the true ones, the raw 32).
 *     Other values (total pairs; misses): 1: 1627, distance on bunny and
 *     fandisk N = 6 (a tight pair); 3: 432, fandisk N = 6; 4: 318 and 6:
 *     385, bunny and fandisk N = 6. Also measured at 2 and not kept: the
 *     strong cylindrical vertices from the raw tensors with the smoothed
 *     directions (cow N = 4: 21 degrees); SpreadDiskZeros (cow N = 6 314 ->
 *     578, a tight pair on bunny N = 6); without step 9 more pairs (bunny
 *     64 / 29, cow N = 6 402, fandisk N = 6 73, rocker-arm N = 6 8), without
 *     the cone retry of step 7 bunny and fandisk N = 6 miss the distance;
 *     SwarmRounds 5 or PairSmoothingRings 6 on fandisk N = 6: 45 / 61 pairs.
 * 12. Where the 473 pairs of step 11 are (measured, cow N = 4 / cow N = 6 /
 *     fandisk N = 6): opposite pairs of the initial field 146 / 381 / 38,
 *     after the rounds (steps 3-5) 717 / 1576 / 36 (fandisk: and a tight
 *     pair), after the alignment 889 / 1125 / 88, after steps 8-9 93 / 314 /
 *     58. Of the 106 / 192 / 35 paired triangles of the initial field 49 /
 *     116 / 29 touch a constrained vertex with a constrained neighbour more
 *     than pi / 2 away in representation space. Of the 76 / 161 / 42 paired
 *     triangles of the final field 27 / 91 / 15 touch such a vertex, 33 / 93
 *     / 18 an edge with N |c_e| > pi under the K-bar connection of the final
 *     clusters, 51 / 105 / 27 lie in the disk of a cluster of index 0 or
 *     |k| >= 2 (the swarms), and 31 / 100 / 4 are themselves triangles of
 *     discrete holonomy N |H_t| > 3 pi / 4 (57 / 137 / 16 touch one; 72 of
 *     the cow's 5520 triangles are such for N = 4, 192 for N = 6). Step 8's
 *     Laplacian smoothing of these regions under the true transport lowers
 *     the sum of |index| in none of the cow's regions up to its 4 rings (14
 *     / 6 / 5 regions at 0 / 2 / 4 rings for N = 4, 18 / 8 / 5 for N = 6;
 *     at 6-8 rings in one or two of 2-4): the
 *     field that is smooth under the true transport is itself singular at
 *     such a triangle (where the field hardly turns its index is N H_t / 2 pi
 *     rounded), with the opposite index next to it. A consistency filter on
 *     the constraint set (measured, not kept: a constraint dropped
 *     where fewer than a third, half, two thirds or all of its constrained
 *     neighbours agree within pi / 2 in representation space, or made soft
 *     in the initial field with weight 0.1 / 0.01) lowers the initial pairs
 *     (cow N = 4 146 -> 115 at a half) but the final ones only with misses:
 *     a half: 473 -> 354 (fandisk N = 6 58 -> 4), but a tight pair on bunny
 *     N = 6 and fandisk N = 6 at triangles with N |H_t| of 340-380 degrees
 *     and 10.2 degrees on bunny N = 4; a third: 454, bunny and fandisk N = 6
 *     miss the distance; all: cow N = 6 957 pairs at 13.2 degrees; soft 0.1:
 *     415, bunny misses; a half with step 13: 249, bunny N = 4 10.4 degrees,
 *     bunny N = 6 a tight pair.
 * 13. The smoothing's connection (PairSmoothingHolonomy, 3). Steps 8-9
 *     smooth under the connection whose triangle holonomies are the true ones
 *     diffused by 3 sum-preserving steps over the triangle adjacency
 *     (SmoothedHolonomy, as K-bar of step 2 with its 10 steps; least-norm
 *     corrections, ConnectionForCurvature): a triangle's excess holonomy is
 *     spread over a few rings, so the smoothed field turns across it instead
 *     of holding a pair there (thesis 3.4's K-bar, applied to the smoothing
 *     of 3.3.2); singularities are still measured with the true transport.
 *     On the final cow N = 4 field of step 11 the same call of step 8
 *     cancels pairs in 6 regions (93 -> 48) where the true transport cancels
 *     none. Measured, 0 (the true transport) -> 3 (opposite pairs, clusters /
 *     initial singular triangles, minimum distance / d_sing, MeanDeviation
 *     and RawMeanDeviation in degrees, seconds on the 2-core machine while
 *     other work ran):
 *       mesh       N  pairs       clusters     distance / d_sing         dev        raw dev      time
 *       sphere     4  0           6/8          1.1555 / 0.3464           0.0        0.0          0.2 -> 0.0
 *       bumpy      4  0           38/56        1.5554 / 1.5167           2.3        5.2          0.1
 *       bunny      4  0           19 -> 20/72  0.0251 / 0.0250           5.6 -> 4.2 11.9 -> 11.2 1.2 -> 0.6
 *       cow        4  93 -> 68    22 -> 21/154 0.1457 -> 0.1332 / 0.1271 6.6 -> 6.9 15.3 -> 15.6 1.2 -> 2.0
 *       fandisk    4  0           22/34        0.8060 / 0.7616           0.8 -> 0.9 13.8 -> 13.9 0.8 -> 0.6
 *       torus      4  0           0/0          - / 0.3571                0.0        0.3          0.0
 *       rocker-arm 4  1 -> 0      15/44        0.1397 -> 0.1173 / 0.1165 1.4 -> 1.3 9.5          0.2 -> 0.1
 *       eight      4  0           6/8          0.2438 / 0.1120           0.0        7.6          0.2 -> 0.1
 *       sphere     6  0           11/12        0.9289 / 0.3464           0.0        0.0          0.0
 *       bumpy      6  0           28/60        1.5946 / 1.5167           3.8 -> 3.9 5.4          0.2 -> 0.1
 *       bunny      6  2           28/122       0.0263 / 0.0250           5.1 -> 4.6 10.2 -> 9.9  10.4 -> 5.6
 *       cow        6  314 -> 167  26 -> 24/263 0.1318 -> 0.1313 / 0.1271 8.0 -> 8.3 13.2         6.1 -> 2.1
 *       fandisk    6  58 -> 62    23 -> 22/73  0.7662 / 0.7616           2.4 -> 1.9 11.2 -> 11.1 14.3 -> 6.8
 *       torus      6  0           0/0          - / 0.3571                0.0        0.3          0.0
 *       rocker-arm 6  5 -> 2      22 -> 23/76  0.1182 / 0.1165           2.4        8.9          1.1 -> 0.5
 *       eight      6  0           10/12        0.1182 / 0.1120           0.0        7.3          0.3 -> 0.1
 *     In all 473 -> 301 pairs, every criterion kept; fandisk N = 6 has 4
 *     more, rocker-arm N = 4 a distance just above d_sing. Other values
 *     (total pairs, all with the criteria kept): 1: 541 and more (cow N = 4
 *     314: step 9 then runs its rounds on other fields); 2: 339; 5: 321
 *     (bunny 19 / 20); 10: 311 (cow 80 / 164, rocker-arm N = 6 0, fandisk
 *     N = 6 65).
 * 14. The cascade (PairSmoothingCascade, {10, 5, 2, 1, 0}). After steps
 *     8-9, step 8 runs once more under the holonomy diffused by 10, 5, 2 and 1
 *     steps and then under the true transport, coarse to fine, each within
 *     what is left of the deviation budget of steps 8-9 (PairSmoothingDeviation
 *     above the field before step 8, and SwarmDeviation): a pair that the
 *     smoothing under one connection keeps may cancel under another.
 *     Measured (step 13 -> 14; the other cases are unchanged): cow N = 4
 *     68 -> 50 pairs (21 clusters, distance 0.1332 -> 0.1278 / 0.1271, 6.9 ->
 *     7.3 degrees, raw 15.6 -> 15.7), cow N = 6 167 -> 82 (24 clusters, 8.3
 *     -> 8.4 degrees, raw 13.3 -> 13.4), bunny N = 6 2 -> 1; 301 -> 197 in
 *     all (473 before step 13), every criterion kept. Outside the pipeline
 *     (the same calls on the final fields of step 13, a budget of 4 degrees
 *     each): 10, 5, 2, 1, 0: cow 35 / 82, bunny N = 6 1; 0, 1, 2, 5, 10: cow
 *     45 / 85, bunny N = 6 1; fandisk N = 6 and rocker-arm N = 6 keep theirs
 *     (62 / 2) under 10, 0, 1, 5 too.
 * 15. Every passing region of step 9 (SwarmAccumulate, on). Why step 9
 *     left fandisk N = 6 at 62 (measured, per attempt of step 9 on the cone
 *     retry's field of step 8, 88 pairs, d_sing 0.7616): all five regions
 *     together reach 1 pair, but the collapse rounds end at MaximumRounds
 *     with a tight pair (a cluster of index 0, distance 0) that neither step
 *     8, the cascade of step 14 nor the topology editor (CancelTightPairs)
 *     cancels: the distance criterion refuses it in each iteration; a
 *     single region's collapse re-solve (K-bar, constraints off) makes new
 *     pairs (68 -> 73-79 before step 8 cancels them), so only the first
 *     passing region per iteration (88 -> 73 -> 66 -> 62) was kept while the
 *     budget (5.35 degrees) was barely used (1.86). Now steps 9 and 14 run a
 *     second time from the field of step 8 with step 9 trying every region
 *     of an iteration in turn on the field the ones before left (fandisk: 88
 *     -> 73 -> 66 -> 62 -> 36 in the first iteration, four regions kept;
 *     those that reach 0 or 5 pairs are refused at distances 0.30-0.48),
 *     and the result with fewer opposite pairs is kept (none closer than
 *     min(d_sing, the first's distance)). The second pass alone is not the
 *     default because it spends the cow N = 6's budget in step 9 (188 pairs
 *     at 8.27 of 8.41 degrees) and leaves step 14 less: 118 against 82.
 *     Measured (pairs; the other 15 cases, criteria and counts unchanged):
 *       mesh       N  pairs     raw +/-             clusters  distance / d_sing  dev          raw dev
 *       fandisk    6  62 -> 36  61 (37/24) -> 47    22/73     0.7662 / 0.7616    1.86 -> 2.18 11.12 -> 11.34
 *                               (30/17)
 *     197 -> 171 in all, every criterion kept; the second pass runs only
 *     where pairs are left (cow, bunny N = 6, rocker-arm N = 6, fandisk
 *     N = 6), at a cost: paired runs on the 2-core machine during a build,
 *     seconds before -> after: cow N = 4 2.6-4.1 -> 4.2-8.4, cow N = 6
 *     2.3-3.8 -> 5.6-7.2, fandisk N = 6 6.0-10.9 -> 9.1-15.7, bunny N = 6
 *     8.5-9.8 -> 7.7-10.9, rocker-arm N = 6 0.5-0.8 -> 0.7-1.1 (ctest
 *     SharedMeshes 22 -> 28 s). Also measured and not kept: step 14's cascade inside each
 *     attempt of step 9 (fandisk 53, cow N = 6 124); the single region with
 *     the fewest pairs instead of the first (unchanged: 62 / 82).
 * 16. Pairs cancelled on the angles (PeriodJumpCancellation, on;
 *     CancelPairsByPeriodJumps, tsNRoSyPeriodJumps.h). Steps 8, 9 and 14
 *     relax the representation vectors, whose Laplacian may keep a pair of
 *     zeros where the field turns fast. A field's indices are the coboundary
 *     of its period jumps; moving one jump along the dual path from a
 *     pair's positive triangle to its negative one and relaxing the
 *     representation angles of the path's vertices (dilated by 0-5 rings;
 *     the constraints of step 1 soft with AlignmentWeight, then released)
 *     with the jumps fixed gives a field without that pair and with every
 *     other singular triangle in place, as long as no angle residual
 *     reaches pi; each edit is measured (FindSingularities) and kept only
 *     with exactly the intended indices, fewer opposite pairs, fewer
 *     clusters than the initial singular triangles (as steps 8-9), none
 *     closer than min(d_sing, their distance) and
 *     the deviation within the budget of steps 8-9; an edit that passes but
 *     brings two clusters closer than d_sing is tried together with a second
 *     cancellation within d_sing of it (rocker-arm N = 6: cancelled alone,
 *     its last pair left a +3/6 cluster 0.080 from a -1/6 one). Partners up
 *     to twice the linkage (within the linkage only: cow 31 / 63 pairs
 *     instead of 27 / 62; four times: 24 / 61 at 1.5-4 s more). Measured
 *     (pairs after step 15 -> 16, edits kept; the other cases have none;
 *     every criterion kept; seconds on the quiet 2-core machine):
 *       mesh       N  pairs    edits  clusters  distance / d_sing         dev          raw dev        time
 *       cow        4  50 -> 27  8     21 -> 22  0.1278 / 0.1271           7.30 -> 7.98 15.70 -> 15.89 2.9 -> 5.8
 *       cow        6  82 -> 62  5     24        0.1313 / 0.1271           8.38 -> 8.30 13.36 -> 13.31 2.5 -> 4.7
 *       fandisk    6  36 -> 4   6     22        0.7662 / 0.7616           2.18 -> 2.22 11.34 -> 11.31 8.6 -> 9.6-10.1
 *       rocker-arm 6  2 -> 0    2     23 -> 22  0.1182 / 0.1165           2.42 -> 2.28 8.87          0.6
 *       bunny      6  1 -> 0    1     28        0.0263 -> 0.0261 / 0.0250 4.57 -> 4.64 9.92 -> 9.93   5.6 -> 6.3
 *     171 -> 93 in all. What is left: on fandisk N = 6 one cluster of index
 *     -4/6 over a chain of 7 singular triangles, which every passing
 *     cancellation splits into same-sign clusters 0.26-0.67 apart (d_sing
 *     0.76). On the cow the refusals are residuals
 *     reaching pi: the pairs sit where this coarse mesh does not resolve the
 *     surface: 25 of its 27 / 62 of 62 pairs have a member or a neighbour
 *     triangle whose corner normals differ by more than 60 degrees (8% of
 *     its triangles; the other two: 41), where the discrete transport's
 *     holonomy is not the angle defect (triangle 736: H_t = +1.79 against
 *     an angle defect of -1.82; 2266: -2.90 against +1.08); 12 / 30 pairs
 *     have a member whose index is its holonomy's (N H_t / 2 pi rounded,
 *     N |H_t| > pi), which a field could only lose by turning more than
 *     pi on one of its edges. Also measured and not kept: the whole
 *     cluster of a pair re-realised at once (its index sum on the members
 *     nearest its centre, or on the ones whose holonomy holds them):
 *     residuals reach pi in every cow cluster; reweighted least squares
 *     (edges with residuals above 3 pi / 4 weighted up, 3-8 times): cow
 *     N = 4 32 and fandisk N = 6 7 pairs; moving the zeros of a cluster that
 *     a cancellation brings closer than d_sing next to the other cluster:
 *     no case changes.
 */
#ifndef tsGeometryAwareNRoSy_h
#define tsGeometryAwareNRoSy_h

#include "tsCurvatureTensor.h"
#include "tsNRoSy.h"
#include "tsNRoSyPeriodJumps.h"
#include "tsNRoSyRelaxation.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyTopologyEdit.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <vector>

namespace tensorscope
{

struct GeometryAwareOptions
{
  int N = 4;
  double StrongAreaFraction = 0.35;
  /// d_sing; <= 0: 0.1 x the bounding-box diagonal.
  double SingularityDistance = 0.0;
  int CurvatureSmoothing = 10;
  /// Weight of the soft constraints of the global fallback solve.
  double FallbackConstraintWeight = 0.05;
  RelaxationWeights Weights = RelaxationWeights::MeanValue;
  /// Cancel +-1/N pairs still closer than d_sing at the end (topology editor).
  bool CancelClosePairs = false; // slow (many local solves); off by default
  /// Rounds of clustering + local re-solve (each round clusters the
  /// singularities the previous one left).
  int MaximumRounds = 10;
  /// Weight of the directional constraints of step 1 inside R during the
  /// local re-solves (soft; 0: ignored, as in the thesis). Constraints
  /// closer than NodeClearance x d_sing to a node are always ignored.
  double RegionConstraintWeight = 0.0;
  double NodeClearance = 0.25;
  /// Weight of the directional constraints in the final alignment solve
  /// (halved until the singularities stay as they are; 0: no such solve).
  double AlignmentWeight = 1.0;
  /// Linkage of ClusterSingularities in mean edge lengths: singular
  /// triangles closer than this are one singularity (see there).
  double ClusterLinkage = 2.5;
  /// Re-solve globally (soft constraints) if the rounds miss the criteria.
  bool GlobalFallback = false;
  /// Adaptive alignment (step 6): at most this many solves of R with the
  /// directional constraints kept; after each, the weights within
  /// AlignmentRelease x d_sing (at least 2 mean edge lengths) of the
  /// singularities that broke the layout are quartered (0: only the
  /// uniform, halved AlignmentWeight solve).
  int AlignmentIterations = 100;
  double AlignmentRelease = 0.1;
  /// Start the adaptive alignment with hard constraints (else soft with
  /// AlignmentWeight); hard ones make 2-4x more singularities to release.
  bool AlignmentHard = false;
  /// The adaptive alignment may add singularities as long as none is
  /// closer than d_sing to another (thesis 3.4: fewer singularities is
  /// weighed against distortion); false: no more clusters than the rounds.
  bool AlignmentAddsSingularities = true;
  /// Collapse + re-solve rounds the alignment may add where releasing
  /// constraints does not remove the offending singularities.
  int AlignmentRounds = 3;
  /// Cancel tight opposite pairs of the alignment's fields with the
  /// topology editor before judging them.
  bool AlignmentCancelsPairs = true;
  /// KeepConeHolonomy threshold (on N |H_t|, radians) in the rounds and in
  /// the alignment; 0: off (K-bar 0 off the nodes, as in the thesis).
  double ConeHolonomy = 0.0;
  double AlignmentConeHolonomy = 0.0;
  /// Step 7: the threshold of the retry when a pair stays closer than
  /// d_sing (0: no retry).
  double ConeFallback = 2.5;
  /// Step 8: opposite first-order singular triangles closer than the
  /// clustering linkage are cancelled by Laplacian smoothing under the true
  /// transport in regions of up to PairSmoothingRings vertex rings around
  /// them (SmoothOppositeSingularityPairs); only when the rounds re-solved
  /// the field (without a collapse the initial field is kept).
  bool SmoothOppositePairs = true;
  int PairSmoothingRings = 4;
  /// Step 8 releases the directional constraints inside its regions: it may
  /// raise the mean deviation at the constrained vertices by at most this
  /// many degrees.
  double PairSmoothingDeviation = 4.0;
  /// Step 9: iterations of (step 8 without the distance criterion, collapse
  /// rounds of steps 3-5 on the clusters, step 8) that remove the swarms
  /// step 8 leaves (CollapseSwarms); each kept only where it leaves fewer
  /// opposite pairs and keeps the criteria (0: off).
  int SwarmRounds = 3;
  /// Step 9 keeps an iteration only while the mean deviation stays below
  /// this many degrees (issue #8's criterion), besides the budget of
  /// PairSmoothingDeviation that steps 8 and 9 share.
  double SwarmDeviation = 10.0;
  /// Step 4: a node of order |k| >= 3 is realised on a disk one ring wider
  /// as |k| same-sign first-order zeros on a spiral (SpiralDiskElement)
  /// instead of the sampled element r^|k| e^{i k alpha}, whose inner rings
  /// alias into zeros of both signs. Off by default: on the shared meshes it
  /// moves the pairs around rather than removing them (cow N = 6: 1387 ->
  /// 596 opposite pairs, but cow N = 4 misses the deviation criterion and
  /// fandisk N = 6 has 46 instead of 9; see the file comment, step 10;
  /// raw tensors; with CurvatureTensorSmoothing 2 also worse, step 11).
  bool SpreadDiskZeros = false;
  /// Step 1: iterations of SmoothCurvature (tsCurvatureTensor.h) on the
  /// per-vertex curvature tensors before the strong vertices and the
  /// constraint directions are taken (0: the raw tensors of Meyer et al.).
  /// 2: the value that meets the criteria on every shared mesh with the
  /// fewest opposite pairs (step 11).
  int CurvatureTensorSmoothing = 2;
  /// Steps 8-9 (step 13 of the file comment): the Laplacian smoothing of
  /// the pairs runs under the connection whose triangle holonomies are the
  /// true ones diffused by this many sum-preserving steps (SmoothedHolonomy,
  /// like K-bar in step 2) instead of the true transport, so that triangles
  /// with N |H_t| > pi do not force a pair onto the smoothed field.
  /// 0: the true transport (as before). 3: the fewest opposite pairs on the
  /// shared meshes with every criterion kept (step 13).
  int PairSmoothingHolonomy = 3;
  /// Step 14: after steps 8-9, step 8 runs once more under each of these
  /// connections in turn (the holonomy diffused by that many steps, 0: the
  /// true transport), coarse to fine, within what is left of the deviation
  /// budget of steps 8-9 and SwarmDeviation (empty: off).
  std::vector<int> PairSmoothingCascade = { 10, 5, 2, 1, 0 };
  /// Step 15: steps 9 and 14 run a second time from the field of step 8
  /// with step 9 keeping, in each iteration, every single region that
  /// passes (each tried on the field the previous ones left) instead of
  /// the first one; the result with fewer opposite pairs is kept (ties and
  /// a smaller distance keep the first). false: only the first pass.
  bool SwarmAccumulate = true;
  /// Step 16: opposite pairs left after steps 8-15 are cancelled on the
  /// representation angles by a period jump moved along the dual path
  /// between them (CancelPairsByPeriodJumps), in regions of up to
  /// PeriodJumpRings vertex rings, the constraints soft with AlignmentWeight
  /// and then released, within the deviation budget of steps 8-9 (false:
  /// off).
  bool PeriodJumpCancellation = true;
  int PeriodJumpRings = 5;
};

/// A node of the singularity graph.
struct SingularityNode
{
  int Triangle = -1;
  int Index = 0; ///< numerator k (index k/N)
};

struct GeometryAwareResult
{
  std::string Error; ///< empty on success
  std::string Note;  ///< what happened (fallbacks)
  RoSyField Initial, Final;
  std::vector<CurvatureAtVertex> Curvature; ///< what step 1 used (smoothed)
  std::vector<char> Constrained; ///< per vertex
  std::vector<std::complex<double>> ConstraintValue; ///< per vertex (0 if not)
  std::vector<char> Region; ///< per vertex: re-solved in step 4
  std::vector<SingularityNode> Nodes; ///< after clustering
  int Collapses = 0;
  int Rounds = 0; ///< clustering rounds that re-solved the field
  double AlignmentWeight = 0.0; ///< weight the alignment solve kept (0: none)
  /// Singular triangles of the initial field; clusters of the final field
  /// (ClusterSingularities: a higher-order singularity counts once).
  int InitialSingularities = 0, FinalSingularities = 0;
  double SingularityDistance = 0.0;
  double MinimumFinalDistance = 0.0; ///< geodesic (dual graph), inf if < 2
  bool UsedGlobalSolve = false;
  int Cancellations = 0; ///< close pairs cancelled (clean-up and alignment)
  /// Regions of step 8 kept (SmoothOppositeSingularityPairs).
  int PairSmoothings = 0;
  /// Iterations of step 9 kept (CollapseSwarms).
  int SwarmRounds = 0;
  /// Pairs cancelled by period jumps in step 16 (CancelPairsByPeriodJumps).
  int PeriodJumpCancellations = 0;
  /// Mean deviation (degrees, modulo 2 pi / N) of the final field from the
  /// constraint directions of step 1 at the constrained vertices.
  double MeanDeviation = 0.0;
  /// The same against the raw per-vertex principal directions of Meyer et
  /// al. (CurvatureTensorSmoothing 0) at the same vertices, the maximum or
  /// the minimum one as the constraint; equal to MeanDeviation without
  /// smoothing.
  double RawMeanDeviation = 0.0;
  /// Mean angle (degrees, modulo 2 pi / N) between the constraint directions
  /// and the raw ones at the constrained vertices: what the smoothing moved
  /// them (the initial field, hard-constrained, has this RawMeanDeviation).
  double RawConstraintDeviation = 0.0;
  std::vector<std::complex<double>> RawConstraintValue; ///< per vertex (0 if not)
};

/// Signed holonomy of every triangle, wrapped: H_t = S_t - 2 pi h_t.
template <class Angles>
inline std::vector<double> TriangleHolonomy(const TriangleMesh& mesh, const Angles& edgeAngle)
{
  std::vector<double> h(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    double s = 0.0;
    for (int e = 0; e < 3; ++e)
    {
      const int id = mesh.EdgeId[t][e];
      s += (mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1.0 : -1.0) * edgeAngle[id];
    }
    h[t] = s - RoSyTwoPi * TurnsOf(s);
  }
  return h;
}

/// Transport angles whose triangle holonomies are @p target (least-norm
/// correction of @p mesh's connection; sum of target - holonomy must be 0
/// on closed meshes).
inline std::vector<double> ConnectionForCurvature(
  const TriangleMesh& mesh, const RoSyConnection& frames, const std::vector<double>& target)
{
  const int nt = mesh.NumberOfTriangles();
  const std::vector<double> h = TriangleHolonomy(mesh, frames.EdgeAngle);
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs(nt - 1);
  for (int t = 1; t < nt; ++t)
  {
    rhs[t - 1] = target[t] - h[t];
    trip.emplace_back(t - 1, t - 1, 3.0);
    for (int o : mesh.Neighbour[t])
    {
      if (o > 0)
      {
        trip.emplace_back(t - 1, o - 1, -1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> L(nt - 1, nt - 1);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(nt);
  if (solver.info() == Eigen::Success)
  {
    y.tail(nt - 1) = solver.solve(rhs);
  }
  std::vector<double> angle(frames.EdgeAngle.begin(), frames.EdgeAngle.end());
  for (int t = 0; t < nt; ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int id = mesh.EdgeId[t][e];
      angle[id] += (mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1.0 : -1.0) * y[t];
    }
  }
  return angle;
}

/// Multi-source Dijkstra over the triangle adjacency (centroid distances).
inline void TriangleDistances(const TriangleMesh& mesh, const std::vector<int>& sources, std::vector<double>& dist,
  std::vector<int>& owner)
{
  const int nt = mesh.NumberOfTriangles();
  dist.assign(nt, std::numeric_limits<double>::infinity());
  owner.assign(nt, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (size_t i = 0; i < sources.size(); ++i)
  {
    if (dist[sources[i]] > 0.0)
    {
      dist[sources[i]] = 0.0;
      owner[sources[i]] = static_cast<int>(i);
      pq.push({ 0.0, sources[i] });
    }
  }
  while (!pq.empty())
  {
    const auto [d, t] = pq.top();
    pq.pop();
    if (d > dist[t])
    {
      continue;
    }
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0)
      {
        continue;
      }
      const double nd = d + (mesh.Centroid(o) - mesh.Centroid(t)).norm();
      if (nd < dist[o])
      {
        dist[o] = nd;
        owner[o] = owner[t];
        pq.push({ nd, o });
      }
    }
  }
}

/// Edges of the singularity graph (dual of the geodesic Voronoi diagram of
/// @p nodes' triangles): (length, a, b), sorted by length.
inline std::vector<std::tuple<double, int, int>> SingularityGraph(
  const TriangleMesh& mesh, const std::vector<SingularityNode>& nodes)
{
  std::vector<int> src;
  for (const auto& n : nodes)
  {
    src.push_back(n.Triangle);
  }
  std::vector<double> dist;
  std::vector<int> owner;
  TriangleDistances(mesh, src, dist, owner);
  std::map<std::pair<int, int>, double> best;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0 || owner[t] < 0 || owner[o] < 0 || owner[t] == owner[o])
      {
        continue;
      }
      const double len = dist[t] + (mesh.Centroid(o) - mesh.Centroid(t)).norm() + dist[o];
      const auto key = std::minmax(owner[t], owner[o]);
      auto it = best.find(key);
      if (it == best.end() || len < it->second)
      {
        best[key] = len;
      }
    }
  }
  // Nodes sharing a triangle are at distance 0.
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    for (size_t j = i + 1; j < nodes.size(); ++j)
    {
      if (nodes[i].Triangle == nodes[j].Triangle)
      {
        best[{ static_cast<int>(i), static_cast<int>(j) }] = 0.0;
      }
    }
  }
  std::vector<std::tuple<double, int, int>> edges;
  for (const auto& [k, v] : best)
  {
    edges.emplace_back(v, k.first, k.second);
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

/// Calls @p visit(t) for every triangle t whose centroid lies closer than
/// @p radius to the centroid of @p start along centroid paths over the
/// triangle adjacency (Dijkstra cut at the radius; start included).
/// @p visit must not call TrianglesWithin itself (the distances are a
/// per-thread scratch array).
template <typename Visit>
void TrianglesWithin(const TriangleMesh& mesh, int start, double radius, const Visit& visit)
{
  // Distances in a dense scratch array (reset through the touched list):
  // this search runs for every singular triangle of every candidate field.
  thread_local std::vector<double> dist;
  thread_local std::vector<int> touched;
  const size_t nt = static_cast<size_t>(mesh.NumberOfTriangles());
  if (dist.size() < nt)
  {
    dist.assign(nt, std::numeric_limits<double>::infinity());
  }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[start] = 0.0;
  touched.push_back(start);
  pq.push({ 0.0, start });
  while (!pq.empty())
  {
    const auto [d, t] = pq.top();
    pq.pop();
    if (d > dist[t])
    {
      continue;
    }
    visit(t);
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0)
      {
        continue;
      }
      const double nd = d + (mesh.Centroid(o) - mesh.Centroid(t)).norm();
      if (nd < radius && nd < dist[o])
      {
        if (dist[o] == std::numeric_limits<double>::infinity())
        {
          touched.push_back(o);
        }
        dist[o] = nd;
        pq.push({ nd, o });
      }
    }
  }
  for (int t : touched)
  {
    dist[t] = std::numeric_limits<double>::infinity();
  }
  touched.clear();
}

/// The cluster of every singularity of @p sings (ClusterSingularities: a
/// shared vertex, or centroids closer than @p linkage > 0 over the triangle
/// adjacency, single linkage): the id of its cluster's first member.
inline std::vector<int> ClusterMembership(
  const TriangleMesh& mesh, const std::vector<RoSySingularity>& sings, double linkage = 0.0)
{
  const int m = static_cast<int>(sings.size());
  std::vector<int> parent(m);
  for (int i = 0; i < m; ++i)
  {
    parent[i] = i;
  }
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  auto unite = [&](int a, int b) {
    a = find(a);
    b = find(b);
    parent[std::max(a, b)] = std::min(a, b);
  };
  std::map<int, int> byVertex;
  for (int i = 0; i < m; ++i)
  {
    for (int v : mesh.Triangles[sings[i].Triangle])
    {
      auto it = byVertex.find(v);
      if (it == byVertex.end())
      {
        byVertex[v] = i;
      }
      else
      {
        unite(i, it->second);
      }
    }
  }
  if (linkage > 0.0 && m > 1)
  {
    std::map<int, int> byTriangle;
    for (int i = 0; i < m; ++i)
    {
      byTriangle.emplace(sings[i].Triangle, i);
    }
    for (int i = 0; i < m; ++i)
    {
      TrianglesWithin(mesh, sings[i].Triangle, linkage, [&](int t) {
        const auto it = byTriangle.find(t);
        if (it != byTriangle.end())
        {
          unite(it->second, i);
        }
      });
    }
  }
  for (int i = 0; i < m; ++i)
  {
    parent[i] = find(i);
  }
  return parent;
}

/// Singularities grouped into clusters: singular triangles that share a
/// vertex, or (when @p linkage > 0) whose centroids are closer than
/// @p linkage over the triangle adjacency, belong to one cluster (single
/// linkage; ClusterMembership). A cluster is one singularity of the field: a higher-order
/// singularity (a vertex-based field is linear in each triangle, so it
/// realises index k/N, |k| > 1, as |k| first-order zeros within a few
/// rings), or, with index sum 0, a tight pair of opposite singularities.
/// The cluster's triangle is its member nearest to the members' mean
/// centroid, its index the sum.
inline std::vector<SingularityNode> ClusterSingularities(
  const TriangleMesh& mesh, const std::vector<RoSySingularity>& sings, double linkage = 0.0)
{
  const int m = static_cast<int>(sings.size());
  const std::vector<int> root = ClusterMembership(mesh, sings, linkage);
  std::map<int, std::vector<int>> members;
  for (int i = 0; i < m; ++i)
  {
    members[root[i]].push_back(i);
  }
  std::vector<SingularityNode> out;
  for (const auto& [root, list] : members)
  {
    SingularityNode nd;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : list)
    {
      nd.Index += sings[i].IndexNumerator;
      mean += mesh.Centroid(sings[i].Triangle);
    }
    mean /= static_cast<double>(list.size());
    double best = std::numeric_limits<double>::infinity();
    for (int i : list)
    {
      const double d = (mesh.Centroid(sings[i].Triangle) - mean).squaredNorm();
      if (d < best)
      {
        best = d;
        nd.Triangle = sings[i].Triangle;
      }
    }
    out.push_back(nd);
  }
  std::sort(out.begin(), out.end(), [](const SingularityNode& a, const SingularityNode& b) { return a.Triangle < b.Triangle; });
  return out;
}

/// The opposite-sign pairs of singular triangles of @p sings closer than
/// @p linkage (centroid paths over the triangle adjacency) or sharing a
/// vertex: (i, j) with sings[i] positive and sings[j] negative. A
/// vertex-based field realises a higher-order singularity as same-sign
/// first-order zeros within a few rings, so such a pair is never one
/// singularity: it is noise that a designed field should not hold (thesis
/// 3.3.2 cancels such pairs).
inline std::vector<std::pair<int, int>> OppositeSingularityPairs(
  const TriangleMesh& mesh, const std::vector<RoSySingularity>& sings, double linkage)
{
  std::map<int, int> byTriangle;
  for (size_t i = 0; i < sings.size(); ++i)
  {
    byTriangle.emplace(sings[i].Triangle, static_cast<int>(i));
  }
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < sings.size(); ++i)
  {
    if (sings[i].IndexNumerator <= 0)
    {
      continue;
    }
    std::vector<int> found;
    for (size_t j = 0; j < sings.size(); ++j)
    {
      if (sings[j].IndexNumerator < 0 && TrianglesTouch(mesh, sings[i].Triangle, sings[j].Triangle))
      {
        found.push_back(static_cast<int>(j));
      }
    }
    TrianglesWithin(mesh, sings[i].Triangle, linkage, [&](int t) {
      const auto it = byTriangle.find(t);
      if (it != byTriangle.end() && sings[it->second].IndexNumerator < 0)
      {
        found.push_back(it->second);
      }
    });
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    for (int j : found)
    {
      out.emplace_back(static_cast<int>(i), j);
    }
  }
  return out;
}

/// Step 3: collapses the edges of the singularity graph of @p nodes shortest
/// first while one is shorter than @p dsing. The merged node carries the
/// index sum and sits on the path between the two at the fraction
/// |K(p1)| / (|K(p0)| + |K(p1)|) from p0; a merged node of index 0 (a
/// cancelled pair) leaves the graph: it is no singularity, and kept as a
/// node it would hide the closeness of its neighbours (they would not be
/// Voronoi neighbours). The triangles of collapsed nodes are appended to
/// @p collapsed. Returns the number of collapses.
inline int CollapseSingularityGraph(const TriangleMesh& mesh, const std::vector<double>& gauss, double dsing,
  std::vector<SingularityNode>& nodes, std::vector<int>& collapsed)
{
  int count = 0;
  while (nodes.size() >= 2)
  {
    const auto edges = SingularityGraph(mesh, nodes);
    if (edges.empty() || std::get<0>(edges.front()) >= dsing)
    {
      break;
    }
    const int a = std::get<1>(edges.front()), b = std::get<2>(edges.front());
    const SingularityNode na = nodes[a], nb = nodes[b];
    collapsed.push_back(na.Triangle);
    collapsed.push_back(nb.Triangle);
    int merged = na.Triangle;
    if (na.Triangle != nb.Triangle)
    {
      const std::vector<int> path = TrianglePath(mesh, na.Triangle, nb.Triangle, [](int) { return true; });
      const double k0 = gauss[na.Triangle], k1 = gauss[nb.Triangle];
      const double s = k0 + k1 > 0.0 ? k1 / (k0 + k1) : 0.5;
      double total = 0.0;
      for (size_t i = 1; i < path.size(); ++i)
      {
        total += (mesh.Centroid(path[i]) - mesh.Centroid(path[i - 1])).norm();
      }
      double run = 0.0;
      merged = path.empty() ? na.Triangle : path.back();
      for (size_t i = 1; i < path.size(); ++i)
      {
        run += (mesh.Centroid(path[i]) - mesh.Centroid(path[i - 1])).norm();
        if (run >= s * total)
        {
          merged = path[i];
          break;
        }
      }
    }
    nodes.erase(nodes.begin() + std::max(a, b));
    nodes.erase(nodes.begin() + std::min(a, b));
    if (na.Index + nb.Index != 0)
    {
      nodes.push_back({ merged, na.Index + nb.Index });
    }
    ++count;
  }
  return count;
}

/// Angle tau such that a direction at angle beta in the frame of vertex
/// @p from is the direction beta + tau in the frame of @p to (minimal
/// rotation of the normals).
inline double FrameTransport(const RoSyConnection& frames, int from, int to)
{
  const Eigen::Vector3d e = Eigen::Quaterniond::FromTwoVectors(frames.Normal[from], frames.Normal[to]) * frames.E1[from];
  return std::atan2(e.dot(frames.E2[to]), e.dot(frames.E1[to]));
}

/// The disk of a higher-order node: the vertices within @p rings edge rings
/// of @p center, with their ring number.
inline std::vector<std::pair<int, int>> VertexDisk(
  const TriangleMesh& mesh, const std::vector<std::vector<int>>& vertexTriangles, int center, int rings)
{
  std::vector<std::pair<int, int>> out{ { center, 0 } };
  std::map<int, int> seen{ { center, 0 } };
  for (size_t i = 0; i < out.size(); ++i)
  {
    const auto [v, r] = out[i];
    if (r == rings)
    {
      continue;
    }
    for (int t : vertexTriangles[v])
    {
      for (int o : mesh.Triangles[t])
      {
        if (seen.emplace(o, r + 1).second)
        {
          out.emplace_back(o, r + 1);
        }
      }
    }
  }
  return out;
}

/// Discrete cones in K-bar. A vertex-based field is compared across an
/// edge in representation space, i.e. N times the transport angle: where a
/// single triangle's holonomy H_t is large (sharp corners, tiny or very
/// obtuse triangles; fandisk and the bunny have |H_t| up to 64 degrees),
/// taking it out of the connection (K-bar 0 there, thesis 3.4) puts a
/// correction of N |c_e| > pi on one of its edges, and every field smooth
/// under that connection holds a tight +-1/N pair on the two triangles of
/// that edge, which no re-solve can remove. Triangles other than the nodes'
/// with N |H_t| > @p threshold therefore keep their holonomy in K-bar (the
/// surface keeps these cones), and the sum they keep is taken from the other
/// non-node triangles in proportion to their area, so that the integral of
/// K-bar stays 2 pi chi and the nodes keep 2 pi k / N. @p threshold <= 0:
/// off.
inline void KeepConeHolonomy(
  const TriangleMesh& mesh, const RoSyConnection& frames, int n, double threshold, std::vector<double>& target)
{
  if (threshold <= 0.0)
  {
    return;
  }
  const int nt = mesh.NumberOfTriangles();
  const std::vector<double> h = TriangleHolonomy(mesh, frames.EdgeAngle);
  double kept = 0.0, rest = 0.0;
  std::vector<char> cone(nt, 0);
  for (int t = 0; t < nt; ++t)
  {
    if (target[t] == 0.0 && n * std::abs(h[t]) > threshold)
    {
      cone[t] = 1;
      kept += h[t];
    }
    else if (target[t] == 0.0)
    {
      rest += mesh.FaceAreas[t];
    }
  }
  if (kept == 0.0 || rest <= 0.0)
  {
    return;
  }
  for (int t = 0; t < nt; ++t)
  {
    if (cone[t])
    {
      target[t] = h[t];
    }
    else if (target[t] == 0.0)
    {
      target[t] = -kept * mesh.FaceAreas[t] / rest;
    }
  }
}

/// K-bar of step 2: the triangle holonomies smoothed by @p steps
/// sum-preserving diffusion steps over the triangle adjacency.
inline std::vector<double> SmoothedHolonomy(const TriangleMesh& mesh, const RoSyConnection& frames, int steps)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<double> kbar = TriangleHolonomy(mesh, frames.EdgeAngle);
  for (int it = 0; it < steps; ++it)
  {
    std::vector<double> next = kbar;
    for (int t = 0; t < nt; ++t)
    {
      for (int o : mesh.Neighbour[t])
      {
        next[t] += 0.25 * (kbar[o] - kbar[t]); // symmetric exchange: sum kept
      }
    }
    kbar.swap(next);
  }
  return kbar;
}

/// SpreadDiskZeros: the singular element of a node of order k (|k| >= 3) as
/// |k| first-order zeros (index sign(k)/N each, thesis 3.2.1) on a spiral
/// around the disk's centre, w(z) = prod_j (z - z_j) with z the position
/// @p x (in mean edge lengths) in the centre's tangent plane (@p e1, @p e2;
/// conjugated for k < 0), |z_j| = 0.5 + 0.5 j and 1.2 mean edge lengths of
/// arc between consecutive zeros. The element r^|k| e^{i k alpha} sampled at
/// the vertices aliases: a ring of m edges around the centre sees a turn of
/// 2 pi |k| / m per edge, more than pi on every ring with m < 2 |k| (the
/// inner rings of the disk: ring r has about 6 r edges), where the wrapped
/// turn has the wrong sign, so the disk holds zeros of both signs (on the
/// sphere, two nodes of index 4/4: 16 singular triangles, 24 opposite
/// pairs). Along the spiral a ring of radius r encloses about 2 r zeros,
/// fewer than its 6 r edges can carry, and consecutive zeros lie within
/// the clustering linkage (ClusterSingularities sees one singularity).
inline std::complex<double> SpiralDiskElement(
  int order, const Eigen::Vector3d& x, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2)
{
  const std::complex<double> z(x.dot(e1), order > 0 ? x.dot(e2) : -x.dot(e2));
  std::complex<double> w(1.0, 0.0);
  double theta = 0.0;
  for (int j = 0; j < std::abs(order); ++j)
  {
    const double rho = 0.5 + 0.5 * j;
    theta += j > 0 ? 1.2 / rho : 0.0;
    w *= z - std::polar(rho, theta);
  }
  return w;
}

/// Steps 4-5 of one round: K-bar = 2 pi k / N at the nodes, 0 elsewhere; the
/// field is re-solved under that connection in R = {d(p, collapsed) <
/// dsing} with @p current fixed outside. A vertex-based field is linear in
/// each triangle, so a triangle holds at most index +-1/N: a node of order
/// |k| > 1 is realised on a disk of 1 + |k|/3 vertex rings around its
/// triangle's first corner (each ring has about 6r vertices, so the sampled
/// element turns by less than pi per ring edge): the disk's vertices are
/// fixed to the singular element r/R e^{i(k alpha + phi)} (alpha: polar
/// angle in the centre's tangent plane, phase phi fitted to a first solve
/// that has only w = 0 at the centre and K-bar spread over the disk). The
/// |k| first-order zeros of the sampled element then lie in the disk's
/// triangles, which share vertices: ClusterSingularities sees one
/// singularity of index k/N. Directional constraints of step 1 inside R and
/// farther than NodeClearance x dsing from every node are kept as soft
/// constraints (RegionConstraintWeight; the thesis ignores them).
/// @p ownWeights: the weights of @p directional are used as they are (0:
/// hard) instead of @p weight; @p keepDisks: the disks keep their values of
/// @p current (one solve; the alignment of step 6).
inline std::string ResolveAroundNodes(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RelaxationOptions& ropt, const GeometryAwareOptions& opt, double dsing,
  const std::vector<std::vector<int>>& vertexTriangles, const std::vector<SingularityNode>& nodes,
  const std::vector<int>& collapsed, const std::vector<int>& clearFrom,
  const std::vector<RelaxationConstraint>& directional, double weight, const RoSyField& current,
  RoSyField& out, std::vector<char>& region, const std::vector<char>* givenRegion = nullptr,
  bool ownWeights = false, bool keepDisks = false)
{
  const int np = mesh.NumberOfPoints(), nt = mesh.NumberOfTriangles(), n = ropt.N;
  std::vector<double> dist;
  std::vector<int> owner;
  TriangleDistances(mesh, collapsed, dist, owner);
  region.assign(np, 0);
  int nfree = 0;
  if (givenRegion)
  {
    region = *givenRegion;
    nfree = static_cast<int>(std::count(region.begin(), region.end(), 1));
  }
  for (int t = 0; t < nt && !givenRegion; ++t)
  {
    if (dist[t] < dsing)
    {
      for (int v : mesh.Triangles[t])
      {
        nfree += region[v] ? 0 : 1;
        region[v] = 1;
      }
    }
  }
  // K-bar and the disks of the higher-order nodes.
  std::vector<double> target(nt, 0.0);
  struct Disk
  {
    int Order;
    std::vector<std::pair<int, int>> Vertices;
    int Rings;
  };
  std::vector<Disk> disks;
  std::vector<char> inDisk(np, 0);
  for (const auto& nd : nodes)
  {
    if (std::abs(nd.Index) <= 1)
    {
      target[nd.Triangle] += RoSyTwoPi * nd.Index / n;
      continue;
    }
    Disk d;
    d.Order = nd.Index;
    d.Rings = 1 + std::abs(nd.Index) / 3 + (opt.SpreadDiskZeros && std::abs(nd.Index) >= 3 ? 1 : 0);
    d.Vertices = VertexDisk(mesh, vertexTriangles, mesh.Triangles[nd.Triangle][0], d.Rings);
    std::vector<char> mark(np, 0);
    for (const auto& [v, r] : d.Vertices)
    {
      mark[v] = 1;
    }
    double area = 0.0;
    std::vector<int> tris;
    for (const auto& [v, r] : d.Vertices)
    {
      for (int t : vertexTriangles[v])
      {
        const auto& c = mesh.Triangles[t];
        if (mark[c[0]] && mark[c[1]] && mark[c[2]] && std::find(tris.begin(), tris.end(), t) == tris.end())
        {
          tris.push_back(t);
          area += mesh.FaceAreas[t];
        }
      }
    }
    for (int t : tris)
    {
      target[t] += RoSyTwoPi * nd.Index / n * mesh.FaceAreas[t] / area;
    }
    bool inside = true;
    for (const auto& [v, r] : d.Vertices)
    {
      inside = inside && region[v];
    }
    if (inside)
    {
      for (const auto& [v, r] : d.Vertices)
      {
        inDisk[v] = 1;
      }
      disks.push_back(d);
    }
  }
  KeepConeHolonomy(mesh, frames, n, opt.ConeHolonomy, target);
  const std::vector<double> conn = ConnectionForCurvature(mesh, frames, target);
  RoSyRelaxation relax(mesh, frames, ropt, &conn);
  // Directional constraints kept (soft) away from the nodes.
  std::vector<RelaxationConstraint> cons;
  if (weight > 0.0 || ownWeights)
  {
    std::vector<int> src = clearFrom;
    for (const auto& nd : nodes)
    {
      src.push_back(nd.Triangle);
    }
    std::vector<double> dn;
    std::vector<int> on;
    TriangleDistances(mesh, src, dn, on);
    std::vector<double> vd(np, std::numeric_limits<double>::infinity());
    for (int t = 0; t < nt; ++t)
    {
      for (int v : mesh.Triangles[t])
      {
        vd[v] = std::min(vd[v], dn[t]);
      }
    }
    for (const auto& c : directional)
    {
      if (region[c.Vertex] && !inDisk[c.Vertex] && vd[c.Vertex] > opt.NodeClearance * dsing)
      {
        cons.push_back({ c.Vertex, c.Value, ownWeights ? c.Weight : weight });
      }
    }
  }
  if (nfree == np && cons.empty())
  {
    for (const auto& c : directional)
    {
      if (!inDisk[c.Vertex])
      {
        cons.push_back(c); // R is everything: the constraints anchor the field
      }
    }
  }
  if (keepDisks)
  {
    // The disks keep their singular elements of @p current (the alignment
    // solve must not turn them against the field around them).
    for (int v = 0; v < np; ++v)
    {
      region[v] = inDisk[v] ? 0 : region[v];
    }
    return relax.Solve(cons, out, &region, &current);
  }
  std::vector<RelaxationConstraint> first = cons;
  for (const auto& d : disks)
  {
    first.push_back({ d.Vertices.front().first, { 0.0, 0.0 }, 0.0 });
  }
  std::string err = relax.Solve(first, out, &region, &current);
  if (!err.empty() || disks.empty())
  {
    return err;
  }
  // Second solve with the disks fixed to singular elements.
  std::vector<RelaxationConstraint> second = cons;
  const double meanEdge = opt.SpreadDiskZeros ? mesh.MeanEdgeLength() : 1.0; // (once: O(edges))
  for (const auto& d : disks)
  {
    const int c = d.Vertices.front().first;
    const bool spread = opt.SpreadDiskZeros && std::abs(d.Order) >= 3;
    std::complex<double> z(0.0, 0.0);
    double mag = 0.0;
    int count = 0;
    std::vector<std::complex<double>> shape;
    for (const auto& [v, r] : d.Vertices)
    {
      const Eigen::Vector3d x = mesh.Points[v] - mesh.Points[c];
      const double alpha = std::atan2(x.dot(frames.E2[c]), x.dot(frames.E1[c]));
      const double tau = n * FrameTransport(frames, c, v);
      const std::complex<double> e = spread
        ? SpiralDiskElement(d.Order, x / meanEdge, frames.E1[c], frames.E2[c]) * std::polar(1.0, tau)
        : std::polar(static_cast<double>(r) / d.Rings, d.Order * alpha + tau);
      shape.push_back(e);
      if (r == d.Rings)
      {
        z += std::conj(e) * out.W[v];
        mag += std::abs(out.W[v]);
        ++count;
      }
    }
    const std::complex<double> phase = std::abs(z) > 0.0 ? z / std::abs(z) : std::complex<double>(1.0, 0.0);
    double scale = count > 0 && mag > 0.0 ? mag / count : 1.0;
    {
      // The shape's mean magnitude on the outer ring (1 for the sampled
      // element) becomes the field's there.
      double sm = 0.0;
      int sc = 0;
      for (size_t i = 0; i < d.Vertices.size(); ++i)
      {
        if (d.Vertices[i].second == d.Rings)
        {
          sm += std::abs(shape[i]);
          ++sc;
        }
      }
      scale /= sc > 0 && sm > 0.0 ? sm / sc : 1.0;
    }
    for (size_t i = 0; i < d.Vertices.size(); ++i)
    {
      second.push_back({ d.Vertices[i].first, shape[i] * phase * scale, 0.0 });
    }
  }
  RoSyField trial;
  err = relax.Solve(second, trial, &region, &current);
  if (err.empty())
  {
    out.W.swap(trial.W);
  }
  return err;
}

/// Cancels the tight opposite pairs of @p field (clusters of index 0:
/// opposite first-order singularities within the clustering linkage) with
/// the topology editor (tsNRoSyTopologyEdit.h, thesis 3.3: a pair cancelled
/// by a local re-solve in an isolating region, verified). Returns the
/// number of pairs cancelled.
inline int CancelTightPairs(const TriangleMesh& mesh, const RoSyConnection& frames, const RelaxationOptions& ropt,
  double linkage, RoSyField& field)
{
  TopologyEditOptions eopt;
  eopt.Relaxation = ropt;
  eopt.Relaxation.Solver = RelaxationSolver::LDLT;
  const RoSyTopologyEditor editor(mesh, frames, eopt);
  int cancelled = 0;
  std::vector<int> failed;
  for (int attempt = 0; attempt < 16; ++attempt)
  {
    const auto sings = FindSingularities(mesh, frames, field);
    const auto cl = ClusterSingularities(mesh, sings, linkage);
    int ta = -1, tb = -1;
    for (const auto& c : cl)
    {
      if (c.Index != 0 || std::find(failed.begin(), failed.end(), c.Triangle) != failed.end())
      {
        continue;
      }
      // The closest +1/-1 pair of singular triangles near the cluster.
      std::vector<double> dist;
      std::vector<int> owner;
      TriangleDistances(mesh, { c.Triangle }, dist, owner);
      double best = std::numeric_limits<double>::infinity();
      for (const auto& a : sings)
      {
        if (a.IndexNumerator != 1 || dist[a.Triangle] > 2.0 * linkage)
        {
          continue;
        }
        for (const auto& b : sings)
        {
          if (b.IndexNumerator != -1 || dist[b.Triangle] > 2.0 * linkage)
          {
            continue;
          }
          const double d = dist[a.Triangle] + dist[b.Triangle];
          if (d < best)
          {
            best = d;
            ta = a.Triangle;
            tb = b.Triangle;
          }
        }
      }
      if (ta >= 0)
      {
        const TopologyEditResult er = editor.CancelPair(field, ta, tb);
        if (er.Success)
        {
          ++cancelled;
        }
        else
        {
          failed.push_back(c.Triangle);
        }
        break;
      }
      failed.push_back(c.Triangle);
    }
    if (ta < 0)
    {
      break;
    }
  }
  return cancelled;
}

/// Number of singularity clusters of @p sings (ClusterSingularities with
/// @p linkage) and, in @p minDist, their minimum geodesic distance (0 with a
/// cluster of index 0, a tight opposite pair; infinity with fewer than 2).
inline size_t ClusterLayout(
  const TriangleMesh& mesh, const std::vector<RoSySingularity>& sings, double linkage, double& minDist)
{
  const std::vector<SingularityNode> cl = ClusterSingularities(mesh, sings, linkage);
  const auto e = SingularityGraph(mesh, cl);
  minDist = e.empty() ? std::numeric_limits<double>::infinity() : std::get<0>(e.front());
  for (const auto& c : cl)
  {
    minDist = c.Index == 0 ? 0.0 : minDist;
  }
  return cl.size();
}

/// Mean deviation (degrees, modulo 2 pi / N) of @p field from the
/// directional constraints of step 1 at the constrained vertices
/// (@p constrained; @p constraintValue: the representation vectors, thesis
/// 3.1); 0 without constrained vertices.
inline double ConstraintDeviation(const std::vector<char>& constrained,
  const std::vector<std::complex<double>>& constraintValue, int n, const RoSyField& field)
{
  double dev = 0.0;
  int count = 0;
  for (size_t v = 0; v < constrained.size() && v < field.W.size(); ++v)
  {
    if (constrained[v])
    {
      dev += std::abs(std::arg(field.W[v] / constraintValue[v])) / n;
      ++count;
    }
  }
  return count > 0 ? dev / count * 180.0 / RoSyPi : 0.0;
}

/// Connected components (vertices sharing a triangle) of the vertices with
/// @p mask set: @p comp[v] is v's component, -1 off the mask. Returns their
/// number.
inline int VertexComponents(const TriangleMesh& mesh, const std::vector<std::vector<int>>& vertexTriangles,
  const std::vector<char>& mask, std::vector<int>& comp)
{
  const int np = mesh.NumberOfPoints();
  comp.assign(np, -1);
  int ncomp = 0;
  for (int v = 0; v < np; ++v)
  {
    if (!mask[v] || comp[v] >= 0)
    {
      continue;
    }
    std::vector<int> stack{ v };
    comp[v] = ncomp;
    while (!stack.empty())
    {
      const int a = stack.back();
      stack.pop_back();
      for (int t : vertexTriangles[a])
      {
        for (int w : mesh.Triangles[t])
        {
          if (mask[w] && comp[w] < 0)
          {
            comp[w] = ncomp;
            stack.push_back(w);
          }
        }
      }
    }
    ++ncomp;
  }
  return ncomp;
}

/// Step 8, the swarms (SmoothOppositePairs). The re-solves under the K-bar
/// connection and the soft constraints of the alignment leave opposite
/// first-order singular triangles side by side (measured with the true
/// transport, a field smooth under the corrected connection turns by N c_e
/// against it on every edge, and noisy neighbouring constraints disagree by
/// up to pi/N). Thesis 3.3.2 removes such pairs by Laplacian smoothing of
/// the representation field inside a region around them, with parallel
/// transport and the region's boundary fixed: the boundary keeps the index
/// sum inside (a zero-sum pair can vanish, a cluster of index k keeps k).
/// Here the region is the corners of every singular triangle that has an
/// opposite one within @p linkage, dilated by r vertex rings (r = 0 ...
/// @p maxRings); it is relaxed once under the true transport (or the edge
/// angles @p connection, e.g. of the diffused holonomy, step 13; indices are
/// measured with the true transport either way) with the
/// directional constraints released inside, and each connected component of
/// the free vertices is kept only if the sum of |index| over the triangles
/// it touches decreased (opposite zeros cancelled), the clusters number at
/// most max(their present count, @p maxClusters) and come no closer than
/// min(d_sing, their present minimum distance), and the mean deviation from
/// the constraints of step 1 (@p constrained, @p constraintValue) stays
/// within @p maxDeviationIncrease degrees of the one @p field had; if all
/// components together fail, they are tried one by one, largest gain first;
/// a rejected component keeps its values, bit for bit. Every triangle that
/// no kept component touches keeps its index. The region grows by a ring
/// when nothing was kept. Returns the number of components kept.
inline int SmoothOppositeSingularityPairs(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RelaxationOptions& ropt, const std::vector<std::vector<int>>& vertexTriangles, double linkage, double dsing,
  int maxRings, size_t maxClusters, const std::vector<char>& constrained,
  const std::vector<std::complex<double>>& constraintValue, double maxDeviationIncrease, RoSyField& field,
  const std::vector<double>* connection = nullptr)
{
  const int np = mesh.NumberOfPoints(), nt = mesh.NumberOfTriangles(), n = ropt.N;
  auto deviation = [&](const RoSyField& f) { return ConstraintDeviation(constrained, constraintValue, n, f); };
  const double maxDeviation = deviation(field) + maxDeviationIncrease;
  RelaxationOptions o = ropt;
  o.Solver = RelaxationSolver::LDLT; // small regions
  const RoSyRelaxation relax(mesh, frames, o, connection); // the true transport unless given
  int kept = 0;
  for (int rings = 0; rings <= maxRings;)
  {
    std::vector<int> index;
    const auto sings = FindSingularities(mesh, frames, field, &index);
    const auto pairs = OppositeSingularityPairs(mesh, sings, linkage);
    if (pairs.empty())
    {
      break;
    }
    std::vector<char> freeVertex(np, 0);
    std::vector<int> front;
    for (const auto& [i, j] : pairs)
    {
      for (int s : { i, j })
      {
        for (int v : mesh.Triangles[sings[s].Triangle])
        {
          if (!freeVertex[v])
          {
            freeVertex[v] = 1;
            front.push_back(v);
          }
        }
      }
    }
    DilateVertexMask(mesh, vertexTriangles, rings, freeVertex, front);
    // One trial: the free Laplace solution under the true transport, the
    // constraints released (a field of the region's own boundary values).
    // Fixing the higher-order clusters to sampled singular elements as the
    // rounds do (so that their zeros stay together) was tried and left more
    // pairs on the cow, fandisk N = 6 and rocker-arm N = 6.
    RoSyField trial;
    if (!relax.Solve({}, trial, &freeVertex, &field).empty())
    {
      ++rings;
      continue;
    }
    // Connected components of the free vertices (independent problems:
    // their boundaries are fixed) and the triangles each one touches.
    std::vector<int> comp;
    const int ncomp = VertexComponents(mesh, vertexTriangles, freeVertex, comp);
    std::vector<int> before(ncomp, 0), now(ncomp, 0), after;
    FindSingularities(mesh, frames, trial, &after);
    for (int t = 0; t < nt; ++t)
    {
      int c = -1;
      for (int v : mesh.Triangles[t])
      {
        c = comp[v] >= 0 ? comp[v] : c;
      }
      if (c >= 0)
      {
        before[c] += std::abs(index[t]);
        now[c] += std::abs(after[t]);
      }
    }
    // Candidates (-gain, component), largest gain first.
    std::vector<std::pair<int, int>> candidates;
    for (int c = 0; c < ncomp; ++c)
    {
      if (now[c] < before[c])
      {
        candidates.emplace_back(now[c] - before[c], c);
      }
    }
    std::sort(candidates.begin(), candidates.end());
    auto apply = [&](RoSyField& f, int c) {
      for (int v = 0; v < np; ++v)
      {
        if (comp[v] == c)
        {
          f.W[v] = trial.W[v];
        }
      }
    };
    double d0 = 0.0;
    size_t c0 = ClusterLayout(mesh, sings, linkage, d0);
    auto acceptable = [&](const RoSyField& f) {
      double d1 = 0.0;
      const auto s1 = FindSingularities(mesh, frames, f);
      const size_t c1 = ClusterLayout(mesh, s1, linkage, d1);
      return c1 <= std::max(c0, maxClusters) && (d1 >= dsing || d1 >= d0) && deviation(f) <= maxDeviation;
    };
    int keptNow = 0;
    if (!candidates.empty())
    {
      // First all components together, then one by one.
      RoSyField all = field;
      for (const auto& cand : candidates)
      {
        apply(all, cand.second);
      }
      if (acceptable(all))
      {
        field.W.swap(all.W);
        keptNow = static_cast<int>(candidates.size());
      }
      else
      {
        for (const auto& cand : candidates)
        {
          RoSyField one = field;
          apply(one, cand.second);
          if (acceptable(one))
          {
            field.W.swap(one.W);
            ++keptNow;
            c0 = ClusterLayout(mesh, FindSingularities(mesh, frames, field), linkage, d0);
          }
        }
      }
    }
    kept += keptNow;
    if (keptNow == 0)
    {
      ++rings; // nothing cancelled with this region: a wider one
    }
  }
  return kept;
}

/// Step 6, adaptive alignment (see the file comment). Thesis 3.4 wants the
/// field aligned with the principal directions of the strongly curved
/// cylindrical regions (the constraints of step 1) and singular only at the
/// nodes of the collapsed graph (its Fig. 3.11d keeps directional
/// constraints at the boundary of R). The field in R is re-solved with the
/// constraints of step 1 kept (soft with AlignmentWeight, or hard) except
/// within NodeClearance x d_sing of a node; where that breaks the layout
/// (@p strict: a tight opposite pair or a pair closer than d_sing anywhere;
/// otherwise only those with a member that is new, i.e. farther than the
/// clearance from the rounds' clusters; with AlignmentAddsSingularities
/// false also more clusters than the rounds left) the weights around the
/// offending singularities are lowered and R is solved again. Returns true
/// (and replaces res.Final) when such a field was found.
inline bool AdaptiveAlignment(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RelaxationOptions& ropt, const GeometryAwareOptions& opt, double dsing, double linkage,
  const std::vector<std::vector<int>>& vertexTriangles, const std::vector<SingularityNode>& nodes,
  const std::vector<RelaxationConstraint>& cons, const std::vector<double>& gauss, bool strict,
  GeometryAwareResult& res)
{
  GeometryAwareOptions aopt = opt;
  aopt.ConeHolonomy = opt.AlignmentConeHolonomy;
  std::vector<SingularityNode> curNodes = nodes;
  RoSyField base = res.Final;
  int extraRounds = 0;
  const int np = mesh.NumberOfPoints();
  const auto cl0 = ClusterSingularities(mesh, FindSingularities(mesh, frames, res.Final), linkage);
  double d0 = std::numeric_limits<double>::infinity();
  {
    const auto e = SingularityGraph(mesh, cl0);
    d0 = e.empty() ? d0 : std::get<0>(e.front());
    for (const auto& c : cl0)
    {
      d0 = c.Index == 0 ? 0.0 : d0;
    }
  }
  const double dmin = dsing;
  // Distance to the rounds' clusters: a cluster farther than the clearance
  // from all of them is new.
  std::vector<double> toOld;
  {
    std::vector<int> src;
    for (const auto& c : cl0)
    {
      src.push_back(c.Triangle);
    }
    std::vector<int> owner;
    if (src.empty())
    {
      toOld.assign(mesh.NumberOfTriangles(), std::numeric_limits<double>::infinity());
    }
    else
    {
      TriangleDistances(mesh, src, toOld, owner);
    }
  }
  // Per-vertex weight of the kept constraints (0: released; hard: inf).
  const double w0 = opt.AlignmentHard ? std::numeric_limits<double>::infinity() : opt.AlignmentWeight;
  const double wmin = opt.AlignmentWeight / 64.0;
  std::vector<double> active(np, 0.0);
  for (const auto& c : cons)
  {
    active[c.Vertex] = res.Region[c.Vertex] ? w0 : 0.0;
  }
  const std::vector<int> regionTriangles;
  for (int it = 0; it < opt.AlignmentIterations; ++it)
  {
    std::vector<RelaxationConstraint> kept;
    for (const auto& c : cons)
    {
      if (active[c.Vertex] > 0.0)
      {
        kept.push_back({ c.Vertex, c.Value, std::isinf(active[c.Vertex]) ? 0.0 : active[c.Vertex] });
      }
    }
    if (kept.empty())
    {
      return false;
    }
    std::vector<char> region;
    RoSyField next;
    const std::string err = ResolveAroundNodes(mesh, frames, ropt, aopt, dsing, vertexTriangles, curNodes,
      regionTriangles, {}, kept, opt.AlignmentWeight, base, next, region, &res.Region, true, true);
    if (!err.empty())
    {
      return false;
    }
    int cancelled = 0;
    auto cl = ClusterSingularities(mesh, FindSingularities(mesh, frames, next), linkage);
    if (opt.AlignmentCancelsPairs &&
      std::any_of(cl.begin(), cl.end(), [](const SingularityNode& c) { return c.Index == 0; }))
    {
      cancelled = CancelTightPairs(mesh, frames, ropt, linkage, next);
      cl = ClusterSingularities(mesh, FindSingularities(mesh, frames, next), linkage);
    }
    std::vector<char> bad(cl.size(), 0);
    // Strict: every tight pair and pair closer than d_sing breaks the
    // layout; otherwise only those with a new member (farther than the
    // clearance from the rounds' clusters): the rounds' misses stay.
    auto isNew = [&](int i) { return strict || toOld[cl[i].Triangle] > opt.NodeClearance * dsing; };
    for (size_t i = 0; i < cl.size(); ++i)
    {
      bad[i] = cl[i].Index == 0 && isNew(static_cast<int>(i));
    }
    for (const auto& [len, a, b] : SingularityGraph(mesh, cl))
    {
      if (len >= dmin)
      {
        break;
      }
      if (isNew(a) || isNew(b))
      {
        bad[a] = bad[b] = 1;
      }
    }
    if (cl.size() > cl0.size() && !opt.AlignmentAddsSingularities)
    {
      for (size_t i = 0; i < cl.size(); ++i)
      {
        bad[i] = bad[i] || toOld[cl[i].Triangle] > opt.NodeClearance * dsing;
      }
    }
    std::vector<int> src;
    for (size_t i = 0; i < cl.size(); ++i)
    {
      if (bad[i])
      {
        src.push_back(cl[i].Triangle);
      }
    }
    if (src.empty() && cl.size() > cl0.size() && !opt.AlignmentAddsSingularities)
    {
      // More clusters but none new by distance: release around the ones
      // farthest from the rounds' clusters.
      std::vector<std::pair<double, int>> far;
      for (size_t i = 0; i < cl.size(); ++i)
      {
        far.emplace_back(-toOld[cl[i].Triangle], cl[i].Triangle);
      }
      std::sort(far.begin(), far.end());
      for (size_t i = 0; i < cl.size() - cl0.size(); ++i)
      {
        src.push_back(far[i].second);
      }
    }
    if (src.empty())
    {
      res.Cancellations += cancelled;
      res.Final.W.swap(next.W);
      res.AlignmentWeight = opt.AlignmentHard ? std::numeric_limits<double>::infinity() : opt.AlignmentWeight;
      return true;
    }
    std::vector<double> dist;
    std::vector<int> owner;
    TriangleDistances(mesh, src, dist, owner);
    // Release: the weights within the release radius are quartered (hard
    // ones become AlignmentWeight), and dropped below AlignmentWeight / 64:
    // the constraints stay as strong as the layout allows (the noisy Meyer
    // directions of coarse meshes conflict only locally).
    int released = 0;
    const double radius = std::max(opt.AlignmentRelease * dsing, 2.0 * mesh.MeanEdgeLength());
    std::vector<char> hit(np, 0);
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      if (dist[t] < radius)
      {
        for (int v : mesh.Triangles[t])
        {
          hit[v] = 1;
        }
      }
    }
    for (int v = 0; v < np; ++v)
    {
      if (hit[v] && active[v] > 0.0)
      {
        ++released;
        active[v] = std::isinf(active[v]) ? opt.AlignmentWeight : 0.25 * active[v];
        active[v] = active[v] < wmin ? 0.0 : active[v];
      }
    }
    if (released == 0)
    {
      // Nothing left near them: widen the radius until something is.
      for (double r = 2.0 * radius; released == 0 && r < dsing; r *= 2.0)
      {
        for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
        {
          for (int v : mesh.Triangles[t])
          {
            if (dist[t] < r && active[v] > 0.0)
            {
              ++released;
              active[v] = std::isinf(active[v]) ? opt.AlignmentWeight : 0.25 * active[v];
              active[v] = active[v] < wmin ? 0.0 : active[v];
            }
          }
        }
      }
      if (released == 0 && extraRounds < opt.AlignmentRounds)
      {
        // Nothing left to release: the offending singularities come from
        // the nodes' realisation, not from the constraints. One more round
        // of step 3-4 on the clusters of this field (thesis: collapse the
        // pairs closer than d_sing, re-solve around them) with the kept
        // constraints, then the alignment goes on from its result.
        ++extraRounds;
        std::vector<SingularityNode> nd;
        std::vector<int> collapsed;
        for (const auto& c : cl)
        {
          if (c.Index != 0)
          {
            nd.push_back(c);
          }
          else
          {
            collapsed.push_back(c.Triangle);
          }
        }
        CollapseSingularityGraph(mesh, gauss, dsing, nd, collapsed);
        if (collapsed.empty())
        {
          return false;
        }
        std::vector<char> rr;
        RoSyField again;
        const std::string err2 = ResolveAroundNodes(mesh, frames, ropt, aopt, dsing, vertexTriangles, nd, collapsed,
          collapsed, kept, opt.AlignmentWeight, next, again, rr, nullptr, true);
        if (!err2.empty())
        {
          return false;
        }
        for (int v = 0; v < np; ++v)
        {
          res.Region[v] = res.Region[v] || rr[v];
        }
        base.W.swap(again.W);
        curNodes = nd;
        released = 1;
      }
      if (released == 0)
      {
        return false;
      }
    }
  }
  return false;
}

/// Steps 3-5 (thesis 3.4, "Automatic Singularity Clustering"), in rounds:
/// the singularity graph of @p nodes is collapsed below @p dsing
/// (CollapseSingularityGraph), the field res.Final is re-solved around the
/// collapsed nodes (ResolveAroundNodes, the directional constraints of
/// @p cons soft with @p weight in R, 0: ignored as in the thesis), and the
/// next round starts from the clusters of the new field (ClusterSingularities;
/// a cluster of index 0, a tight opposite pair, is re-solved with K-bar 0),
/// until no two clusters are closer than @p dsing, at most @p maxRounds
/// rounds. @p pending: triangles to re-solve without a node; @p everCollapsed:
/// the triangles collapsed so far (the constraints near them stay off in R).
/// On return @p nodes are the nonzero clusters of res.Final; res.Region,
/// res.Collapses, res.Rounds and res.Nodes are updated. Returns an error
/// message (empty on success).
inline std::string CollapseRounds(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RelaxationOptions& ropt, const GeometryAwareOptions& opt, double dsing, double linkage,
  const std::vector<std::vector<int>>& vertexTriangles, const std::vector<double>& gauss,
  const std::vector<RelaxationConstraint>& cons, double weight, int maxRounds, std::vector<SingularityNode>& nodes,
  std::vector<int>& pending, std::vector<int>& everCollapsed, GeometryAwareResult& res)
{
  const int np = mesh.NumberOfPoints();
  for (int round = 0; round < maxRounds; ++round)
  {
    std::vector<int> collapsedTriangles = pending;
    const int collapses = CollapseSingularityGraph(mesh, gauss, dsing, nodes, collapsedTriangles);
    if (collapsedTriangles.empty())
    {
      break;
    }
    res.Collapses += collapses;
    everCollapsed.insert(everCollapsed.end(), collapsedTriangles.begin(), collapsedTriangles.end());
    ++res.Rounds;
    if (round == 0)
    {
      res.Nodes = nodes;
    }
    std::vector<char> region;
    RoSyField next;
    const std::string err = ResolveAroundNodes(mesh, frames, ropt, opt, dsing, vertexTriangles, nodes,
      collapsedTriangles, everCollapsed, cons, weight, res.Final, next, region);
    if (!err.empty())
    {
      return err;
    }
    res.Final.W.swap(next.W);
    for (int v = 0; v < np; ++v)
    {
      res.Region[v] = res.Region[v] || region[v];
    }
    const auto sings = FindSingularities(mesh, frames, res.Final);
    const auto clusters = ClusterSingularities(mesh, sings, linkage);
    nodes.clear();
    pending.clear();
    for (const auto& c : clusters)
    {
      if (c.Index != 0)
      {
        nodes.push_back(c);
      }
      else
      {
        pending.push_back(c.Triangle); // a tight +- pair: cancelled next round
      }
    }
    res.Nodes = nodes;
    const auto graph = SingularityGraph(mesh, nodes);
    const bool done = pending.empty() && (graph.empty() || std::get<0>(graph.front()) >= dsing);
    if (done)
    {
      break;
    }
  }
  return std::string();
}

/// Step 9, collapse rounds for the swarms (SwarmRounds). The pairs step 8
/// leaves are swarms whose cancellation splits a single-linkage cluster:
/// the chain of + and - triangles hides same-sign singularities closer than
/// d_sing (fandisk N = 4: a cluster of index 2 becomes two +1/4
/// singularities 0.39 apart, d_sing 0.76), so step 8 refuses it. Thesis 3.4
/// merges singularities closer than d_sing by collapsing the edges of the
/// singularity graph and re-solving around the merged node; here each
/// iteration (a) runs step 8 without the distance criterion
/// (SmoothOppositeSingularityPairs with d_sing 0: the pairs cancel and the
/// hidden singularities show), then, on the regions (a) changed, all
/// together and else one connected region at a time (the first that passes
/// is kept; with @p accumulate, step 15, every one that passes, each tried
/// on the field the ones before left), (b) runs the collapse rounds of steps 3-5 on the clusters of
/// that field (CollapseRounds, RegionConstraintWeight as in the rounds: the
/// exposed same-sign singularities merge into a node of higher order, a
/// disk) and (c) step 8 with every criterion; a result is kept only if it
/// has fewer opposite pairs (OppositeSingularityPairs), at most max(the
/// clusters before, @p maxClusters) clusters, none closer than min(d_sing,
/// the minimum before), and a mean deviation below @p maxDeviation.
/// Otherwise res keeps its field, bit for bit, and the step ends. Step 8's
/// smoothing runs under @p connection (see there). At most
/// opt.SwarmRounds iterations; returns the number kept (res.Collapses,
/// res.Rounds and res.PairSmoothings count those of the kept iterations).
inline int CollapseSwarms(const TriangleMesh& mesh, const RoSyConnection& frames, const RelaxationOptions& ropt,
  const GeometryAwareOptions& opt, double dsing, double linkage, const std::vector<std::vector<int>>& vertexTriangles,
  const std::vector<double>& gauss, const std::vector<RelaxationConstraint>& cons, size_t maxClusters,
  double maxDeviation, std::vector<int>& everCollapsed, GeometryAwareResult& res,
  const std::vector<double>* connection = nullptr, bool accumulate = false)
{
  const int np = mesh.NumberOfPoints(), n = ropt.N;
  auto deviation = [&](const RoSyField& f) { return ConstraintDeviation(res.Constrained, res.ConstraintValue, n, f); };
  // (b) and (c) on res.Final with the values of @p exposed on @p take; kept
  // in res when the result passes.
  auto attempt = [&](const RoSyField& exposed, const std::vector<int>& comp, int take) {
    const auto sings = FindSingularities(mesh, frames, res.Final);
    const size_t pairs0 = OppositeSingularityPairs(mesh, sings, linkage).size();
    double d0 = 0.0;
    const size_t c0 = ClusterLayout(mesh, sings, linkage, d0);
    GeometryAwareResult trial = res;
    for (int v = 0; v < np; ++v)
    {
      if (comp[v] >= 0 && (take < 0 || comp[v] == take))
      {
        trial.Final.W[v] = exposed.W[v];
      }
    }
    // (b) Collapse rounds (steps 3-5) on the clusters of that field.
    std::vector<SingularityNode> nodes;
    std::vector<int> pending;
    for (const auto& c : ClusterSingularities(mesh, FindSingularities(mesh, frames, trial.Final), linkage))
    {
      if (c.Index != 0)
      {
        nodes.push_back(c);
      }
      else
      {
        pending.push_back(c.Triangle);
      }
    }
    std::vector<int> ever = everCollapsed;
    const std::string err = CollapseRounds(mesh, frames, ropt, opt, dsing, linkage, vertexTriangles, gauss, cons,
      opt.RegionConstraintWeight, opt.MaximumRounds, nodes, pending, ever, trial);
    if (!err.empty())
    {
      return false;
    }
    // (c) Step 8 with every criterion.
    trial.PairSmoothings +=
      SmoothOppositeSingularityPairs(mesh, frames, ropt, vertexTriangles, linkage, dsing, opt.PairSmoothingRings,
        maxClusters, res.Constrained, res.ConstraintValue, maxDeviation - deviation(trial.Final), trial.Final,
        connection);
    const auto s1 = FindSingularities(mesh, frames, trial.Final);
    double d1 = 0.0;
    const size_t c1 = ClusterLayout(mesh, s1, linkage, d1);
    const size_t pairs1 = OppositeSingularityPairs(mesh, s1, linkage).size();
    if (!(pairs1 < pairs0 && c1 <= std::max(c0, maxClusters) && (d1 >= dsing || d1 >= d0) &&
          deviation(trial.Final) < maxDeviation))
    {
      return false;
    }
    res = std::move(trial);
    everCollapsed.swap(ever);
    return true;
  };
  int kept = 0;
  for (int it = 0; it < opt.SwarmRounds; ++it)
  {
    if (OppositeSingularityPairs(mesh, FindSingularities(mesh, frames, res.Final), linkage).empty())
    {
      break;
    }
    // (a) Step 8 without the distance criterion.
    RoSyField exposed = res.Final;
    if (SmoothOppositeSingularityPairs(mesh, frames, ropt, vertexTriangles, linkage, 0.0, opt.PairSmoothingRings,
          maxClusters, res.Constrained, res.ConstraintValue, maxDeviation - deviation(exposed), exposed,
          connection) == 0)
    {
      break;
    }
    // The regions it changed: all together, else one by one.
    std::vector<char> changed(np, 0);
    for (int v = 0; v < np; ++v)
    {
      changed[v] = exposed.W[v] != res.Final.W[v];
    }
    std::vector<int> comp;
    const int ncomp = VertexComponents(mesh, vertexTriangles, changed, comp);
    int keptNow = attempt(exposed, comp, -1) ? 1 : 0;
    for (int c = 0; c < ncomp && ncomp > 1 && (keptNow == 0 || accumulate); ++c)
    {
      keptNow += attempt(exposed, comp, c) ? 1 : 0;
    }
    if (keptNow == 0)
    {
      break;
    }
    kept += keptNow;
  }
  return kept;
}

/// Step 16, pairs cancelled on the angles (PeriodJumpCancellation). Steps 8,
/// 9 and 14 smooth the representation vectors, whose Laplacian may keep or
/// open a pair of zeros where the field turns fast; here each opposite pair
/// of @p field closer than twice @p linkage (closest first) is cancelled by
/// moving a period jump along the dual path between its triangles and
/// relaxing the representation angles of that path's vertices, dilated by
/// 0 ... @p maxRings rings, with every other vertex fixed
/// (tsNRoSyPeriodJumps.h, RealiseIndices), the constrained vertices there
/// soft with @p constraintWeight, then released. An edit is kept only if the
/// field then has exactly the intended indices (the pair gone, every other
/// singular triangle as it was), fewer opposite pairs, at most
/// @p maxClusters clusters, none closer than min(d_sing, their present
/// distance), and a mean deviation from the constraints of step 1 of at most
/// @p maxDeviation degrees; else the field stays bit for bit. An edit that
/// is refused only by the layout is tried together with each second
/// cancellation within d_sing of it (one cancellation may leave zeros of
/// its cluster closer than d_sing to an opposite one that a second removes).
/// Passes repeat while one keeps an edit. Returns the number of edits kept.
inline int CancelPairsByPeriodJumps(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RelaxationOptions& ropt, const std::vector<std::vector<int>>& vertexTriangles, double linkage, double dsing,
  int maxRings, size_t maxClusters, const std::vector<char>& constrained,
  const std::vector<std::complex<double>>& constraintValue, double maxDeviation, double constraintWeight,
  RoSyField& field)
{
  const int np = mesh.NumberOfPoints(), n = field.N;
  std::vector<AngleTarget> targets;
  for (int v = 0; v < np && constraintWeight > 0.0; ++v)
  {
    if (constrained[v])
    {
      targets.push_back({ v, constraintValue[v], constraintWeight });
    }
  }
  std::vector<int> index;
  auto sings = FindSingularities(mesh, frames, field, &index);
  size_t pairs = OppositeSingularityPairs(mesh, sings, linkage).size();
  if (pairs == 0)
  {
    return 0;
  }
  LargeVector<int> jumps = PeriodJumps(mesh, frames, field); // of field, kept with it
  const RoSyRelaxation relax(mesh, frames, ropt); // for its symmetric edge weights
  double dist = 0.0;
  ClusterLayout(mesh, sings, linkage, dist);
  // The opposite pairs of @p s within twice the linkage (a pair's positive
  // zero may sit on a triangle whose holonomy holds it, its negative one
  // cancel with another), closest first: (distance, positive, negative).
  auto candidatesOf = [&](const std::vector<RoSySingularity>& s) {
    std::vector<std::tuple<double, int, int>> c;
    for (const auto& [i, j] : OppositeSingularityPairs(mesh, s, 2.0 * linkage))
    {
      c.emplace_back((mesh.Centroid(s[i].Triangle) - mesh.Centroid(s[j].Triangle)).norm(), s[i].Triangle,
        s[j].Triangle);
    }
    std::sort(c.begin(), c.end());
    return c;
  };
  auto acceptable = [&](const RoSyField& f, size_t& p1, double& d1) {
    const auto s1 = FindSingularities(mesh, frames, f);
    const size_t c1 = ClusterLayout(mesh, s1, linkage, d1);
    p1 = OppositeSingularityPairs(mesh, s1, linkage).size();
    return p1 < pairs && c1 <= maxClusters && (d1 >= dsing || d1 >= dist) &&
      ConstraintDeviation(constrained, constraintValue, n, f) <= maxDeviation;
  };
  auto attempt = [&](const std::vector<int>& target, int p0, int q0) {
    for (int rings = 0; rings <= maxRings; ++rings)
    {
      for (const bool soft : { true, false })
      {
        if (soft && targets.empty())
        {
          continue;
        }
        const std::vector<AngleTarget>& t1 = soft ? targets : std::vector<AngleTarget>();
        RoSyField trial = field;
        if (!RealiseIndices(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), vertexTriangles, jumps,
              target, rings, t1, trial)
               .empty())
        {
          continue; // a residual reached pi: the indices are not the intended ones
        }
        size_t p1 = 0;
        double d1 = 0.0;
        const bool withinBudget = ConstraintDeviation(constrained, constraintValue, n, trial) <= maxDeviation;
        bool ok = withinBudget && acceptable(trial, p1, d1);
        if (!ok && withinBudget)
        {
          // Two cancellations together: one may leave a cluster whose
          // remaining zeros come closer than d_sing to an opposite one
          // nearby, which a second cancellation within d_sing of the first
          // (same region size) removes.
          std::vector<int> index1;
          const auto s1 = FindSingularities(mesh, frames, trial, &index1);
          const LargeVector<int> jumps1 = PeriodJumps(mesh, frames, trial);
          const Eigen::Vector3d c0 = 0.5 * (mesh.Centroid(p0) + mesh.Centroid(q0));
          for (const auto& [d, p, q] : candidatesOf(s1))
          {
            if ((mesh.Centroid(p) - c0).norm() > dsing && (mesh.Centroid(q) - c0).norm() > dsing)
            {
              continue; // far from the first one: it cannot be what the first one exposed
            }
            std::vector<int> target2 = index1;
            --target2[p];
            ++target2[q];
            RoSyField second = trial;
            if (RealiseIndices(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), vertexTriangles, jumps1,
                  target2, rings, t1, second)
                  .empty() &&
              acceptable(second, p1, d1))
            {
              trial.W.swap(second.W);
              ok = true;
              break;
            }
          }
        }
        if (ok)
        {
          field.W.swap(trial.W);
          sings = FindSingularities(mesh, frames, field, &index);
          jumps = PeriodJumps(mesh, frames, field);
          pairs = p1;
          dist = d1;
          return true;
        }
      }
    }
    return false;
  };
  int kept = 0;
  for (bool progress = true; progress && pairs > 0;)
  {
    progress = false;
    for (const auto& [d, p, q] : candidatesOf(sings))
    {
      if (index[p] <= 0 || index[q] >= 0)
      {
        continue; // an earlier edit of this pass changed them
      }
      std::vector<int> target = index;
      --target[p];
      ++target[q];
      if (attempt(target, p, q))
      {
        ++kept;
        progress = true;
      }
    }
  }
  return kept;
}

/// Runs the pipeline of thesis 3.4 on a closed, connected mesh.
inline GeometryAwareResult GeometryAwareFieldOnce(
  const TriangleMesh& mesh, const RoSyConnection& frames, const GeometryAwareOptions& opt)
{
  GeometryAwareResult res;
  const int np = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  const int n = opt.N;
  if (n < 1)
  {
    res.Error = "the symmetry order N must be at least 1";
    return res;
  }
  {
    const std::string err = CheckDesignMesh(mesh, true);
    if (!err.empty())
    {
      res.Error = err;
      return res;
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& c : mesh.Triangles)
  {
    for (int v : c)
    {
      lo = lo.cwiseMin(mesh.Points[v]);
      hi = hi.cwiseMax(mesh.Points[v]);
    }
  }
  const double dsing = opt.SingularityDistance > 0.0 ? opt.SingularityDistance : 0.1 * (hi - lo).norm();
  res.SingularityDistance = dsing;
  const double linkage = opt.ClusterLinkage * mesh.MeanEdgeLength();

  // 1. Curvature and constraints.
  const std::vector<CurvatureAtVertex> rawCurvature = ComputeCurvature(mesh, frames);
  res.Curvature = SmoothCurvature(mesh, frames, rawCurvature, opt.CurvatureTensorSmoothing);
  std::vector<int> order;
  double totalArea = 0.0;
  for (int v = 0; v < np; ++v)
  {
    if (res.Curvature[v].Area > 0.0)
    {
      order.push_back(v);
      totalArea += res.Curvature[v].Area;
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return res.Curvature[a].Rho > res.Curvature[b].Rho || (res.Curvature[a].Rho == res.Curvature[b].Rho && a < b);
  });
  res.Constrained.assign(np, 0);
  res.ConstraintValue.assign(np, { 0.0, 0.0 });
  res.RawConstraintValue.assign(np, { 0.0, 0.0 });
  std::vector<RelaxationConstraint> cons;
  double acc = 0.0;
  for (int v : order)
  {
    if (acc >= opt.StrongAreaFraction * totalArea)
    {
      break;
    }
    acc += res.Curvature[v].Area;
    const CurvatureAtVertex& c = res.Curvature[v];
    const double a = std::abs(c.Phi);
    if (a >= RoSyPi / 8.0 && a <= 3.0 * RoSyPi / 8.0)
    {
      const double turn = c.Phi > 0.0 ? 0.0 : 0.5 * RoSyPi;
      res.Constrained[v] = 1;
      res.ConstraintValue[v] = std::polar(1.0, n * (c.Theta + turn));
      res.RawConstraintValue[v] = std::polar(1.0, n * (rawCurvature[v].Theta + turn));
      cons.push_back({ v, res.ConstraintValue[v], 0.0 });
    }
  }
  if (cons.empty())
  {
    // No strongly curved cylindrical region (e.g. a sphere): one direction
    // at the most anisotropic vertex fixes the field's rotation.
    int best = order.empty() ? 0 : order.front();
    double an = -1.0;
    for (int v : order)
    {
      const double d = res.Curvature[v].Kappa1 - res.Curvature[v].Kappa2;
      if (d > an)
      {
        an = d;
        best = v;
      }
    }
    res.Constrained[best] = 1;
    res.ConstraintValue[best] = std::polar(1.0, n * res.Curvature[best].Theta);
    res.RawConstraintValue[best] = std::polar(1.0, n * rawCurvature[best].Theta);
    cons.push_back({ best, res.ConstraintValue[best], 0.0 });
    res.Note += "no strongly curved cylindrical region: one direction constraint at vertex " +
      std::to_string(best) + ". ";
  }

  // 2. Smoothed K-bar and the initial field.
  const std::vector<double> kbar = SmoothedHolonomy(mesh, frames, opt.CurvatureSmoothing);
  RelaxationOptions ropt;
  ropt.N = n;
  ropt.Weights = opt.Weights;
  {
    const std::vector<double> conn = ConnectionForCurvature(mesh, frames, kbar);
    RoSyRelaxation relax(mesh, frames, ropt, &conn);
    const std::string err = relax.Solve(cons, res.Initial);
    if (!err.empty())
    {
      res.Error = "initial field: " + err;
      return res;
    }
  }
  const auto initialSings = FindSingularities(mesh, frames, res.Initial);
  res.InitialSingularities = static_cast<int>(initialSings.size());

  // Gauss curvature density per triangle (for the merge position).
  std::vector<double> gauss(nt, 0.0);
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      gauss[t] += std::abs(rawCurvature[v].GaussCurvature) / 3.0; // the angle defect, not smoothed
    }
  }

  // 3.-5. Clustering and local re-solves, in rounds.
  std::vector<std::vector<int>> vertexTriangles(np);
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      vertexTriangles[v].push_back(t);
    }
  }
  res.Final = res.Initial;
  res.Region.assign(np, 0);
  // Round 0: the nodes are the singular triangles of the initial field
  // (thesis); later rounds: the singularity clusters of the current field.
  std::vector<SingularityNode> nodes;
  for (const auto& s : initialSings)
  {
    nodes.push_back({ s.Triangle, s.IndexNumerator });
  }
  std::vector<int> everCollapsed; // constraints near these stay off in R
  std::vector<int> pending; // triangles to re-solve without a node (tight pairs)
  {
    const std::string err = CollapseRounds(mesh, frames, ropt, opt, dsing, linkage, vertexTriangles, gauss, cons,
      opt.RegionConstraintWeight, opt.MaximumRounds, nodes, pending, everCollapsed, res);
    if (!err.empty())
    {
      res.Error = "local re-solve: " + err;
      return res;
    }
  }
  // 6. Alignment: the rounds fixed the singularities with the directional
  // constraints off near them; the field in R is re-solved once more with
  // the constraints of 1 soft everywhere in R except within NodeClearance x
  // dsing of the remaining singularities, and kept only when the
  // singularities stay as they are (same clusters, indices and distances);
  // otherwise the weight is halved.
  // Clusters and their minimum distance (0 with a tight opposite pair).
  auto layout = [&](const RoSyField& f, double& minDist) {
    const auto cl = ClusterSingularities(mesh, FindSingularities(mesh, frames, f), linkage);
    const auto e = SingularityGraph(mesh, cl);
    minDist = e.empty() ? std::numeric_limits<double>::infinity() : std::get<0>(e.front());
    for (const auto& c : cl)
    {
      minDist = c.Index == 0 ? 0.0 : minDist;
    }
    return cl.size();
  };
  bool aligned = false;
  if (res.Rounds > 0 && opt.AlignmentIterations > 0 && (opt.AlignmentWeight > 0.0 || opt.AlignmentHard))
  {
    // First with the distance criterion everywhere, then (if that fails)
    // keeping only what the rounds already missed.
    const std::vector<char> region0 = res.Region;
    aligned = AdaptiveAlignment(mesh, frames, ropt, opt, dsing, linkage, vertexTriangles, nodes, cons, gauss, true, res);
    if (!aligned)
    {
      res.Region = region0;
      aligned = AdaptiveAlignment(mesh, frames, ropt, opt, dsing, linkage, vertexTriangles, nodes, cons, gauss, false, res);
    }
    if (!aligned)
    {
      res.Region = region0;
    }
  }
  if (!aligned && res.Rounds > 0 && opt.AlignmentWeight > 0.0)
  {
    std::vector<int> regionTriangles;
    double d0 = 0.0;
    const size_t c0 = layout(res.Final, d0);
    for (double w = opt.AlignmentWeight; w >= opt.AlignmentWeight / 64.0; w *= 0.5)
    {
      std::vector<char> region;
      RoSyField next;
      const std::string err = ResolveAroundNodes(mesh, frames, ropt, opt, dsing, vertexTriangles, nodes,
        regionTriangles, {}, cons, w, res.Final, next, region, &res.Region);
      if (!err.empty())
      {
        break;
      }
      double d1 = 0.0;
      const size_t c1 = layout(next, d1);
      if (c1 <= c0 && d1 >= std::min(d0, dsing))
      {
        res.Final.W.swap(next.W);
        res.AlignmentWeight = w;
        break;
      }
    }
  }
  auto minimumDistance = [&](const std::vector<RoSySingularity>& s) {
    const std::vector<SingularityNode> cl = ClusterSingularities(mesh, s, linkage);
    for (const auto& c : cl)
    {
      if (c.Index == 0)
      {
        return 0.0; // a tight pair of opposite singularities
      }
    }
    const auto e = SingularityGraph(mesh, cl);
    return e.empty() ? std::numeric_limits<double>::infinity() : std::get<0>(e.front());
  };
  {
    const auto s = FindSingularities(mesh, frames, res.Final);
    const bool ok = static_cast<int>(ClusterSingularities(mesh, s, linkage).size()) < res.InitialSingularities &&
      !(minimumDistance(s) < dsing);
    if (!ok && res.Rounds > 0 && opt.GlobalFallback)
    {
      // Global fallback: the K-bar of the nodes on the whole surface, the
      // constraints of 1 soft.
      std::vector<double> target(nt, 0.0);
      for (const auto& nd : nodes)
      {
        target[nd.Triangle] += RoSyTwoPi * nd.Index / n;
      }
      const std::vector<double> conn = ConnectionForCurvature(mesh, frames, target);
      RoSyRelaxation relax(mesh, frames, ropt, &conn);
      std::vector<RelaxationConstraint> soft = cons;
      for (auto& c : soft)
      {
        c.Weight = opt.FallbackConstraintWeight;
      }
      RoSyField global;
      const std::string err = relax.Solve(soft, global);
      if (!err.empty())
      {
        res.Error = "final field: " + err;
        return res;
      }
      res.Final = global;
      res.UsedGlobalSolve = true;
      res.Note += "the local re-solves left singularities closer than d_sing; re-solved globally. ";
    }
  }
  // 6. Clean-up: opposite first-order singularities still closer than
  // d_sing are cancelled with the topology editor (tsNRoSyTopologyEdit.h).
  if (opt.CancelClosePairs)
  {
    TopologyEditOptions eopt;
    eopt.Relaxation = ropt;
    RoSyTopologyEditor editor(mesh, frames, eopt);
    std::vector<std::pair<int, int>> failed;
    for (int attempt = 0; attempt < 200; ++attempt)
    {
      const auto sings = FindSingularities(mesh, frames, res.Final);
      std::vector<int> src;
      for (const auto& x : sings)
      {
        src.push_back(x.Triangle);
      }
      double best = dsing;
      int ba = -1, bb = -1;
      for (size_t i = 0; i < sings.size(); ++i)
      {
        if (sings[i].IndexNumerator != 1)
        {
          continue;
        }
        std::vector<double> dist;
        std::vector<int> owner;
        TriangleDistances(mesh, { sings[i].Triangle }, dist, owner);
        for (size_t j = 0; j < sings.size(); ++j)
        {
          const std::pair<int, int> key(sings[i].Triangle, sings[j].Triangle);
          if (sings[j].IndexNumerator == -1 && dist[sings[j].Triangle] < best &&
            std::find(failed.begin(), failed.end(), key) == failed.end())
          {
            best = dist[sings[j].Triangle];
            ba = sings[i].Triangle;
            bb = sings[j].Triangle;
          }
        }
      }
      if (ba < 0)
      {
        break;
      }
      const TopologyEditResult er = editor.CancelPair(res.Final, ba, bb);
      if (er.Success)
      {
        ++res.Cancellations;
      }
      else
      {
        failed.emplace_back(ba, bb);
      }
    }
  }
  if (opt.SmoothOppositePairs && res.Rounds > 0) // else the initial field is kept (nothing collapsed)
  {
    const size_t maxClusters =
      opt.AlignmentAddsSingularities ? static_cast<size_t>(std::max(res.InitialSingularities - 1, 0)) : 0;
    // Steps 8 and 9 together raise the mean deviation by at most
    // PairSmoothingDeviation.
    const double maxDeviation =
      ConstraintDeviation(res.Constrained, res.ConstraintValue, n, res.Final) + opt.PairSmoothingDeviation;
    // Step 13: the smoothing's connection (PairSmoothingHolonomy; 0 steps:
    // the true transport, nullptr).
    auto diffusedConnection = [&](int steps) {
      return steps > 0 ? ConnectionForCurvature(mesh, frames, SmoothedHolonomy(mesh, frames, steps))
                       : std::vector<double>();
    };
    const std::vector<double> pairConnection = diffusedConnection(opt.PairSmoothingHolonomy);
    const std::vector<double>* pc = pairConnection.empty() ? nullptr : &pairConnection;
    // The cascade's connections, each solved once (step 15 runs the cascade
    // a second time); nullptr: the true transport.
    std::map<int, std::vector<double>> cascadeConnections;
    auto cascadeConnection = [&](int steps) -> const std::vector<double>* {
      auto it = cascadeConnections.find(steps);
      if (it == cascadeConnections.end())
      {
        it = cascadeConnections.emplace(steps, diffusedConnection(steps)).first;
      }
      return it->second.empty() ? nullptr : &it->second;
    };
    res.PairSmoothings = SmoothOppositeSingularityPairs(mesh, frames, ropt, vertexTriangles, linkage, dsing,
      opt.PairSmoothingRings, maxClusters, res.Constrained, res.ConstraintValue, opt.PairSmoothingDeviation, res.Final,
      pc);
    // Steps 9 and 14 on r (step 15: with accumulate, a second pass).
    auto swarmsAndCascade = [&](GeometryAwareResult& r, std::vector<int>& ever, bool accumulate) {
      r.SwarmRounds = CollapseSwarms(mesh, frames, ropt, opt, dsing, linkage, vertexTriangles, gauss, cons,
        maxClusters, std::min(maxDeviation, opt.SwarmDeviation), ever, r, pc, accumulate);
      // Step 14: step 8 again under the connections of PairSmoothingCascade.
      for (int steps : opt.PairSmoothingCascade)
      {
        const double left = std::min(maxDeviation, opt.SwarmDeviation) -
          ConstraintDeviation(r.Constrained, r.ConstraintValue, n, r.Final);
        if (!(left > 0.0) ||
          OppositeSingularityPairs(mesh, FindSingularities(mesh, frames, r.Final), linkage).empty())
        {
          break;
        }
        r.PairSmoothings += SmoothOppositeSingularityPairs(mesh, frames, ropt, vertexTriangles, linkage, dsing,
          opt.PairSmoothingRings, maxClusters, r.Constrained, r.ConstraintValue, left, r.Final,
          cascadeConnection(steps));
      }
    };
    // Step 15 starts from this field; without pairs left here neither pass
    // changes it (both keep only fewer pairs), so no copy is needed.
    const bool accumulate =
      opt.SwarmAccumulate && !OppositeSingularityPairs(mesh, FindSingularities(mesh, frames, res.Final), linkage).empty();
    GeometryAwareResult second = accumulate ? res : GeometryAwareResult();
    std::vector<int> secondEver = accumulate ? everCollapsed : std::vector<int>();
    swarmsAndCascade(res, everCollapsed, false);
    const auto firstSings = FindSingularities(mesh, frames, res.Final);
    const size_t firstPairs = OppositeSingularityPairs(mesh, firstSings, linkage).size();
    if (accumulate && firstPairs > 0)
    {
      // Step 15: every passing region of an iteration of step 9 kept.
      swarmsAndCascade(second, secondEver, true);
      const auto s2 = FindSingularities(mesh, frames, second.Final);
      if (OppositeSingularityPairs(mesh, s2, linkage).size() < firstPairs &&
        minimumDistance(s2) >= std::min(dsing, minimumDistance(firstSings)))
      {
        res = std::move(second);
        everCollapsed.swap(secondEver);
        res.Note += "step 9 kept every passing region (step 15). ";
      }
    }
    // Step 16: the pairs left, cancelled on the angles.
    if (opt.PeriodJumpCancellation)
    {
      res.PeriodJumpCancellations = CancelPairsByPeriodJumps(mesh, frames, ropt, vertexTriangles, linkage, dsing,
        opt.PeriodJumpRings, maxClusters, res.Constrained, res.ConstraintValue,
        std::min(maxDeviation, opt.SwarmDeviation), opt.AlignmentWeight, res.Final);
    }
  }
  const auto finalSings = FindSingularities(mesh, frames, res.Final);
  res.FinalSingularities = static_cast<int>(ClusterSingularities(mesh, finalSings, linkage).size());
  res.MinimumFinalDistance = minimumDistance(finalSings);
  res.MeanDeviation = ConstraintDeviation(res.Constrained, res.ConstraintValue, n, res.Final);
  res.RawMeanDeviation = ConstraintDeviation(res.Constrained, res.RawConstraintValue, n, res.Final);
  {
    RoSyField constraints;
    constraints.N = n;
    constraints.W.assign(res.ConstraintValue.begin(), res.ConstraintValue.end());
    res.RawConstraintDeviation = ConstraintDeviation(res.Constrained, res.RawConstraintValue, n, constraints);
  }
  return res;
}

/// Runs the pipeline of thesis 3.4 on a closed, connected mesh (steps 1-7,
/// see the file comment). When the result still has two singularities
/// closer than d_sing and ConeFallback > 0, steps 3-6 run again with the
/// discrete cones of KeepConeHolonomy kept in K-bar (threshold ConeFallback)
/// in the rounds, then in the rounds and the alignment; the first result
/// that meets the distance is returned (else the first one).
inline GeometryAwareResult GeometryAwareField(
  const TriangleMesh& mesh, const RoSyConnection& frames, const GeometryAwareOptions& opt)
{
  GeometryAwareResult res = GeometryAwareFieldOnce(mesh, frames, opt);
  if (!res.Error.empty() || opt.ConeFallback <= 0.0 || !(res.MinimumFinalDistance < res.SingularityDistance))
  {
    return res;
  }
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    GeometryAwareOptions o = opt;
    o.ConeHolonomy = opt.ConeFallback;
    o.AlignmentConeHolonomy = attempt == 0 ? opt.AlignmentConeHolonomy : opt.ConeFallback;
    o.ConeFallback = 0.0;
    GeometryAwareResult other = GeometryAwareFieldOnce(mesh, frames, o);
    if (other.Error.empty() && other.MinimumFinalDistance >= other.SingularityDistance)
    {
      other.Note += attempt == 0 ? "cones kept in K-bar during the rounds. "
                                 : "cones kept in K-bar during the rounds and the alignment. ";
      return other;
    }
  }
  return res;
}

} // namespace tensorscope

#endif
