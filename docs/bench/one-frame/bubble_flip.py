"""Bubble-pixel error of renders against a reference, as in README.md here.

Usage: bubble_flip.py REFERENCE.png BACKDROP.png TEST.png...
The mask is where REFERENCE differs from BACKDROP (the same frame without bubbles) by
at least one level; for each TEST it prints the mean and the 99th percentile of
NVIDIA's reference FLIP (LDR) over the masked pixels, and writes TEST_flip.png.
"""
import sys, numpy as np, flip_evaluator as flip
from PIL import Image
ref=sys.argv[1]; nob=sys.argv[2]
R=np.asarray(Image.open(ref).convert('RGB')).astype(np.int16)
B=np.asarray(Image.open(nob).convert('RGB')).astype(np.int16)
mask=(np.abs(R-B).max(axis=2)>=1)
print('coverage', mask.mean())
for t in sys.argv[3:]:
    fm,mean,_=flip.evaluate(ref, t, "LDR", applyMagma=False)
    fm=np.asarray(fm).squeeze()
    m=fm[mask]
    print(t, 'bubble mean %.4f p99 %.3f'%(m.mean(), np.percentile(m,99)))
    img=(np.clip(fm,0,1)*255).astype(np.uint8)
    Image.fromarray(img).resize((img.shape[1]*3,img.shape[0]*3),Image.NEAREST).save(t.replace('.png','_flip.png'))
