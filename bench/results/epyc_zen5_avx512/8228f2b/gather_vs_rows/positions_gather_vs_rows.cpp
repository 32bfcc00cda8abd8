#include <immintrin.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(){
  const int N=4428, P=16000, REP=20000;
  std::vector<double> x(N),y(N),z(N),r(N); std::vector<double> aos(4*N);
  for(int i=0;i<N;i++){x[i]=i*0.1;y[i]=i*0.2;z[i]=i*0.3;r[i]=1;aos[4*i]=x[i];aos[4*i+1]=y[i];aos[4*i+2]=z[i];aos[4*i+3]=1;}
  std::vector<int> a(P),b(P); for(int p=0;p<P;p++){a[p]=(p/4)%N; b[p]=(a[p]+1+rand()%60)%N;}
  __m512d acc=_mm512_setzero_pd();
  auto t0=std::chrono::steady_clock::now();
  for(int rep=0;rep<REP;rep++) for(int p=0;p<P;p+=8){
    __m256i ia=_mm256_loadu_si256((__m256i*)&a[p]), ib=_mm256_loadu_si256((__m256i*)&b[p]);
    __m512d dx=_mm512_sub_pd(_mm512_i32gather_pd(ib,x.data(),8),_mm512_i32gather_pd(ia,x.data(),8));
    __m512d dy=_mm512_sub_pd(_mm512_i32gather_pd(ib,y.data(),8),_mm512_i32gather_pd(ia,y.data(),8));
    __m512d dz=_mm512_sub_pd(_mm512_i32gather_pd(ib,z.data(),8),_mm512_i32gather_pd(ia,z.data(),8));
    acc=_mm512_add_pd(acc,_mm512_add_pd(_mm512_mul_pd(dx,dx),_mm512_add_pd(_mm512_mul_pd(dy,dy),_mm512_mul_pd(dz,dz))));
  }
  auto t1=std::chrono::steady_clock::now();
  // AoS: load 8 rows of 4 for b and a, transpose
  auto cols=[&](const int* idx, __m512d& X, __m512d& Y, __m512d& Z){
    const double* base=aos.data();
    __m512d r01=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(base+4*idx[0])),_mm256_loadu_pd(base+4*idx[4]),1);
    __m512d r23=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(base+4*idx[1])),_mm256_loadu_pd(base+4*idx[5]),1);
    __m512d r45=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(base+4*idx[2])),_mm256_loadu_pd(base+4*idx[6]),1);
    __m512d r67=_mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(base+4*idx[3])),_mm256_loadu_pd(base+4*idx[7]),1);
    // r01 = [row0 | row4], r23=[row1|row5], r45=[row2|row6], r67=[row3|row7]
    __m512d t0=_mm512_unpacklo_pd(r01,r23); // x0 x1 z0 z1 | x4 x5 z4 z5
    __m512d t1=_mm512_unpackhi_pd(r01,r23); // y0 y1 r0 r1 | ...
    __m512d t2=_mm512_unpacklo_pd(r45,r67); // x2 x3 z2 z3
    __m512d t3=_mm512_unpackhi_pd(r45,r67);
    X=_mm512_shuffle_f64x2(t0,t2,0x88); // lanes? 128-bit blocks: t0[0],t0[2],t2[0],t2[2] -> x0x1 x4x5 x2x3 x6x7
    Y=_mm512_shuffle_f64x2(t1,t3,0x88);
    Z=_mm512_shuffle_f64x2(t0,t2,0xdd);
  };
  __m512d acc2=_mm512_setzero_pd();
  for(int rep=0;rep<REP;rep++) for(int p=0;p<P;p+=8){
    __m512d ax,ay,az,bx,by,bz; cols(&a[p],ax,ay,az); cols(&b[p],bx,by,bz);
    __m512d dx=_mm512_sub_pd(bx,ax),dy=_mm512_sub_pd(by,ay),dz=_mm512_sub_pd(bz,az);
    acc2=_mm512_add_pd(acc2,_mm512_add_pd(_mm512_mul_pd(dx,dx),_mm512_add_pd(_mm512_mul_pd(dy,dy),_mm512_mul_pd(dz,dz))));
  }
  auto t2=std::chrono::steady_clock::now();
  double s1=std::chrono::duration<double>(t1-t0).count(), s2=std::chrono::duration<double>(t2-t1).count();
  printf("gather %.3f s  aos %.3f s  ratio %.2f  (%g %g) ns/batch %.2f %.2f\n",s1,s2,s1/s2,_mm512_reduce_add_pd(acc),_mm512_reduce_add_pd(acc2), s1*1e9/(REP*P/8.), s2*1e9/(REP*P/8.));
}
