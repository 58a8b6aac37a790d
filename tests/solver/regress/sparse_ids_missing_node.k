*KEYWORD
*TITLE
base deck
*NODE
99999999999999999999999             0.0             0.0             0.0       0       0
       2             1.0             0.0             0.0       0       0
       3             1.0             1.0             0.0       0       0
       4             0.0             1.0             0.0       0       0
*ELEMENT_SHELL
       1       1       1       2       3       4
*PART
plate
         1         1         1
*SECTION_SHELL
         1         2       1.0         2
       0.1       0.1       0.1       0.1
*MAT_ELASTIC
         1    7.85e-9  210000.0       0.3
*DEFINE_CURVE
         1
       0.0       1.0
       1.0       1.0
*CONTROL_TERMINATION
    1.0e-5
*END
$ regress: issue 16 item 2, as reported: node ids 99999999, 2, 3, 4 (sparse) hid the missing node 1
$ (IdIndex::find returned 4294967295 for an absent id); run died with "double free or corruption".
$ expect-check: 2
$ expect-run: 2
$ expect-stderr: sparse_ids_missing_node.k:10: error: *ELEMENT_SHELL 1 field N1: node 1 is not defined
