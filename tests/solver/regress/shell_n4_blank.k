*KEYWORD
*TITLE
base deck
*NODE
       1             0.0             0.0             0.0       0       0
       2             1.0             0.0             0.0       0       0
       3             1.0             1.0             0.0       0       0
       4             0.0             1.0             0.0       0       0
*ELEMENT_SHELL
       1       1       1       2       3
*PART
plate
         1         1         1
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
$ regress: issue 16 item 3: a shell card with N4 blank is read as a triangle (N4 = N3), with a warning saying so.
$ expect-check: 0
$ expect-run: 0
$ expect-stderr: shell_n4_blank.k:10: warning: *ELEMENT_SHELL element 1: N4 is blank; read as a triangle (N4 = N3
