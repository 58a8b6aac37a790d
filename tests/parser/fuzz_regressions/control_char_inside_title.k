*KEYWORD
*TITLE
Test for Frazer-Nash Material Model                                     
$
$  LSTC Example
$
$  Last Modified: Septem id6
         1
$
*DATConditions - Prescribed %otion
$
$$$$$$$$$$$$$$CT
$: 000E+00      1.86100006E+01
      9.00000000E+00      2.1 scaslf    rwpnal    islchk   8700008E+01
      1. shlthk$
$ This is supplementary matÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ. Kleinbach, O. Martynenko, J. Promi:s, D.F.B. Haeufle, J. Fehr, S. Sc.F.B. Haeuflel EngineerinÈg Onhine, 2017.
$
$ If you use this mtaeriaÿÿl model for scientific purposes, please cite
$ the original research article.
$
*KEYWORDÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ. Kleinbach, O. Martynenko, J. Promi:s, D.F.B. H 0.0           val2     prmr3      val3     prmr4    oses, please cite
$ the original research ar   00000000E+ p0enoptticle.
$
*KEYWORDÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ'ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ  ÿÿÿÿÿÿÿÿÿÿÿÿÿ. Kleinbach, O. Martynenko, J. Promi:s, D.F.B. Haeufle,*INCLUDE_PATHSchYYYYYYYYYYYYYYY   0.0          -0.113       7       7
*END
