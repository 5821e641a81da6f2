// Written by peel 0.1.0 from scene 'tiny'. Do not edit: run peel again.
// Include povray/peel.inc first; put this folder on the library path (+L).
#declare tiny_Surfaces = 2;
// The curls' mesh2 are in tiny_curls.inc, parsed here unless Peel_No_Curls
// is declared (then every surface is flat paint and its mask).
#ifdef (Peel_No_Curls) #declare tiny_Curls_Loaded = 0; #else #declare tiny_Curls_Loaded = 1;
  #ifdef (tiny_Folder) #include concat(tiny_Folder, "tiny_curls.inc") #else #include "tiny_curls.inc" #end
#end

// surface a: 0.3 x 0.2, curls in 3536 triangles
#declare tiny_a_Width = 0.300000;
#declare tiny_a_Height = 0.200000;
#declare tiny_a_Thickness = 0.0003000;
#declare tiny_a_Mask = "tiny_a_mask.png";
#declare tiny_a_HasCurls = tiny_Curls_Loaded;
#if (!tiny_a_HasCurls) #declare tiny_a_Curls = 0; #end
#macro tiny_a_Object(PaintT, BaseT, UnderT)
  #declare Peel_Surface_Thickness = tiny_a_Thickness;
  Peel_Surface(tiny_a_Width, tiny_a_Height, tiny_a_Mask, tiny_a_HasCurls, tiny_a_Curls, PaintT, BaseT, UnderT)
  #undef Peel_Surface_Thickness
#end

// surface b: 0.2 x 0.2, curls in 2010 triangles
#declare tiny_b_Width = 0.200000;
#declare tiny_b_Height = 0.200000;
#declare tiny_b_Thickness = 0.0003000;
#declare tiny_b_Mask = "tiny_b_mask.png";
#declare tiny_b_HasCurls = tiny_Curls_Loaded;
#if (!tiny_b_HasCurls) #declare tiny_b_Curls = 0; #end
#macro tiny_b_Object(PaintT, BaseT, UnderT)
  #declare Peel_Surface_Thickness = tiny_b_Thickness;
  Peel_Surface(tiny_b_Width, tiny_b_Height, tiny_b_Mask, tiny_b_HasCurls, tiny_b_Curls, PaintT, BaseT, UnderT)
  #undef Peel_Surface_Thickness
#end

// every surface, for #for (I, 0, tiny_Surfaces - 1): by index in scene order
#declare tiny_Names = array[2] {
  "a", "b"
}
#declare tiny_Widths = array[2] {
  0.300000, 0.200000
}
#declare tiny_Heights = array[2] {
  0.200000, 0.200000
}
#declare tiny_Masks = array[2] {
  "tiny_a_mask.png", "tiny_b_mask.png"
}
#declare tiny_HasCurls = array[2] {
  tiny_a_HasCurls, tiny_b_HasCurls
}
#declare tiny_Curls = array[2];
#if (tiny_a_HasCurls) #declare tiny_Curls[0] = tiny_a_Curls; #end
#if (tiny_b_HasCurls) #declare tiny_Curls[1] = tiny_b_Curls; #end
#macro tiny_Object(I, PaintT, BaseT, UnderT)
  Peel_Surface_Of(tiny_Widths, tiny_Heights, tiny_Masks, tiny_HasCurls, tiny_Curls, I, PaintT, BaseT, UnderT)
#end
