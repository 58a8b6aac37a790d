*KEYWORD
*TITLE
base deck
*NODE
       1             0.0             0.0             0.0       0       0
       2             1.0             0.0             0.0       0       0
       3             1.0             1.0             0.0       0       0
       4             0.0             1.0             0.0       0       0
*ELEMENT_SHELL
       1       1       1       2       3       4
*PART
plate
         1         1         9
*SECTION_SHELL
         1         2       1.0         2
       0.1       0.1       0.1       0.1
*MAT_ELASTIC
         1   7.85e-9  210000.0       0.3
*DEFINE_CURVE
         1
       0.0       1.0
       1.0       1.0
*CONTROL_TERMINATION
    1.0e-5
*END
$ regress: issue 16 item 3: an error on *PART field MID names the card that holds MID (line 13), not the title line.
$ expect-check: 2
$ expect-run: 2
$ expect-stderr: part_mid_location.k:13: error: *PART 1 field MID: material 9 is not defined
