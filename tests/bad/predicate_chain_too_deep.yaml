# 300 predicates, each calling the next: deeper than the 256 calls that
# may be open at once while one is evaluated.
kind: env
extends: ../../specs/envs/tabletop_sim.yaml
name: deep_chain
predicates:
  c0:
    params: {o: object}
    def: "c1(o)"
  c1:
    params: {o: object}
    def: "c2(o)"
  c2:
    params: {o: object}
    def: "c3(o)"
  c3:
    params: {o: object}
    def: "c4(o)"
  c4:
    params: {o: object}
    def: "c5(o)"
  c5:
    params: {o: object}
    def: "c6(o)"
  c6:
    params: {o: object}
    def: "c7(o)"
  c7:
    params: {o: object}
    def: "c8(o)"
  c8:
    params: {o: object}
    def: "c9(o)"
  c9:
    params: {o: object}
    def: "c10(o)"
  c10:
    params: {o: object}
    def: "c11(o)"
  c11:
    params: {o: object}
    def: "c12(o)"
  c12:
    params: {o: object}
    def: "c13(o)"
  c13:
    params: {o: object}
    def: "c14(o)"
  c14:
    params: {o: object}
    def: "c15(o)"
  c15:
    params: {o: object}
    def: "c16(o)"
  c16:
    params: {o: object}
    def: "c17(o)"
  c17:
    params: {o: object}
    def: "c18(o)"
  c18:
    params: {o: object}
    def: "c19(o)"
  c19:
    params: {o: object}
    def: "c20(o)"
  c20:
    params: {o: object}
    def: "c21(o)"
  c21:
    params: {o: object}
    def: "c22(o)"
  c22:
    params: {o: object}
    def: "c23(o)"
  c23:
    params: {o: object}
    def: "c24(o)"
  c24:
    params: {o: object}
    def: "c25(o)"
  c25:
    params: {o: object}
    def: "c26(o)"
  c26:
    params: {o: object}
    def: "c27(o)"
  c27:
    params: {o: object}
    def: "c28(o)"
  c28:
    params: {o: object}
    def: "c29(o)"
  c29:
    params: {o: object}
    def: "c30(o)"
  c30:
    params: {o: object}
    def: "c31(o)"
  c31:
    params: {o: object}
    def: "c32(o)"
  c32:
    params: {o: object}
    def: "c33(o)"
  c33:
    params: {o: object}
    def: "c34(o)"
  c34:
    params: {o: object}
    def: "c35(o)"
  c35:
    params: {o: object}
    def: "c36(o)"
  c36:
    params: {o: object}
    def: "c37(o)"
  c37:
    params: {o: object}
    def: "c38(o)"
  c38:
    params: {o: object}
    def: "c39(o)"
  c39:
    params: {o: object}
    def: "c40(o)"
  c40:
    params: {o: object}
    def: "c41(o)"
  c41:
    params: {o: object}
    def: "c42(o)"
  c42:
    params: {o: object}
    def: "c43(o)"
  c43:
    params: {o: object}
    def: "c44(o)"
  c44:
    params: {o: object}
    def: "c45(o)"
  c45:
    params: {o: object}
    def: "c46(o)"
  c46:
    params: {o: object}
    def: "c47(o)"
  c47:
    params: {o: object}
    def: "c48(o)"
  c48:
    params: {o: object}
    def: "c49(o)"
  c49:
    params: {o: object}
    def: "c50(o)"
  c50:
    params: {o: object}
    def: "c51(o)"
  c51:
    params: {o: object}
    def: "c52(o)"
  c52:
    params: {o: object}
    def: "c53(o)"
  c53:
    params: {o: object}
    def: "c54(o)"
  c54:
    params: {o: object}
    def: "c55(o)"
  c55:
    params: {o: object}
    def: "c56(o)"
  c56:
    params: {o: object}
    def: "c57(o)"
  c57:
    params: {o: object}
    def: "c58(o)"
  c58:
    params: {o: object}
    def: "c59(o)"
  c59:
    params: {o: object}
    def: "c60(o)"
  c60:
    params: {o: object}
    def: "c61(o)"
  c61:
    params: {o: object}
    def: "c62(o)"
  c62:
    params: {o: object}
    def: "c63(o)"
  c63:
    params: {o: object}
    def: "c64(o)"
  c64:
    params: {o: object}
    def: "c65(o)"
  c65:
    params: {o: object}
    def: "c66(o)"
  c66:
    params: {o: object}
    def: "c67(o)"
  c67:
    params: {o: object}
    def: "c68(o)"
  c68:
    params: {o: object}
    def: "c69(o)"
  c69:
    params: {o: object}
    def: "c70(o)"
  c70:
    params: {o: object}
    def: "c71(o)"
  c71:
    params: {o: object}
    def: "c72(o)"
  c72:
    params: {o: object}
    def: "c73(o)"
  c73:
    params: {o: object}
    def: "c74(o)"
  c74:
    params: {o: object}
    def: "c75(o)"
  c75:
    params: {o: object}
    def: "c76(o)"
  c76:
    params: {o: object}
    def: "c77(o)"
  c77:
    params: {o: object}
    def: "c78(o)"
  c78:
    params: {o: object}
    def: "c79(o)"
  c79:
    params: {o: object}
    def: "c80(o)"
  c80:
    params: {o: object}
    def: "c81(o)"
  c81:
    params: {o: object}
    def: "c82(o)"
  c82:
    params: {o: object}
    def: "c83(o)"
  c83:
    params: {o: object}
    def: "c84(o)"
  c84:
    params: {o: object}
    def: "c85(o)"
  c85:
    params: {o: object}
    def: "c86(o)"
  c86:
    params: {o: object}
    def: "c87(o)"
  c87:
    params: {o: object}
    def: "c88(o)"
  c88:
    params: {o: object}
    def: "c89(o)"
  c89:
    params: {o: object}
    def: "c90(o)"
  c90:
    params: {o: object}
    def: "c91(o)"
  c91:
    params: {o: object}
    def: "c92(o)"
  c92:
    params: {o: object}
    def: "c93(o)"
  c93:
    params: {o: object}
    def: "c94(o)"
  c94:
    params: {o: object}
    def: "c95(o)"
  c95:
    params: {o: object}
    def: "c96(o)"
  c96:
    params: {o: object}
    def: "c97(o)"
  c97:
    params: {o: object}
    def: "c98(o)"
  c98:
    params: {o: object}
    def: "c99(o)"
  c99:
    params: {o: object}
    def: "c100(o)"
  c100:
    params: {o: object}
    def: "c101(o)"
  c101:
    params: {o: object}
    def: "c102(o)"
  c102:
    params: {o: object}
    def: "c103(o)"
  c103:
    params: {o: object}
    def: "c104(o)"
  c104:
    params: {o: object}
    def: "c105(o)"
  c105:
    params: {o: object}
    def: "c106(o)"
  c106:
    params: {o: object}
    def: "c107(o)"
  c107:
    params: {o: object}
    def: "c108(o)"
  c108:
    params: {o: object}
    def: "c109(o)"
  c109:
    params: {o: object}
    def: "c110(o)"
  c110:
    params: {o: object}
    def: "c111(o)"
  c111:
    params: {o: object}
    def: "c112(o)"
  c112:
    params: {o: object}
    def: "c113(o)"
  c113:
    params: {o: object}
    def: "c114(o)"
  c114:
    params: {o: object}
    def: "c115(o)"
  c115:
    params: {o: object}
    def: "c116(o)"
  c116:
    params: {o: object}
    def: "c117(o)"
  c117:
    params: {o: object}
    def: "c118(o)"
  c118:
    params: {o: object}
    def: "c119(o)"
  c119:
    params: {o: object}
    def: "c120(o)"
  c120:
    params: {o: object}
    def: "c121(o)"
  c121:
    params: {o: object}
    def: "c122(o)"
  c122:
    params: {o: object}
    def: "c123(o)"
  c123:
    params: {o: object}
    def: "c124(o)"
  c124:
    params: {o: object}
    def: "c125(o)"
  c125:
    params: {o: object}
    def: "c126(o)"
  c126:
    params: {o: object}
    def: "c127(o)"
  c127:
    params: {o: object}
    def: "c128(o)"
  c128:
    params: {o: object}
    def: "c129(o)"
  c129:
    params: {o: object}
    def: "c130(o)"
  c130:
    params: {o: object}
    def: "c131(o)"
  c131:
    params: {o: object}
    def: "c132(o)"
  c132:
    params: {o: object}
    def: "c133(o)"
  c133:
    params: {o: object}
    def: "c134(o)"
  c134:
    params: {o: object}
    def: "c135(o)"
  c135:
    params: {o: object}
    def: "c136(o)"
  c136:
    params: {o: object}
    def: "c137(o)"
  c137:
    params: {o: object}
    def: "c138(o)"
  c138:
    params: {o: object}
    def: "c139(o)"
  c139:
    params: {o: object}
    def: "c140(o)"
  c140:
    params: {o: object}
    def: "c141(o)"
  c141:
    params: {o: object}
    def: "c142(o)"
  c142:
    params: {o: object}
    def: "c143(o)"
  c143:
    params: {o: object}
    def: "c144(o)"
  c144:
    params: {o: object}
    def: "c145(o)"
  c145:
    params: {o: object}
    def: "c146(o)"
  c146:
    params: {o: object}
    def: "c147(o)"
  c147:
    params: {o: object}
    def: "c148(o)"
  c148:
    params: {o: object}
    def: "c149(o)"
  c149:
    params: {o: object}
    def: "c150(o)"
  c150:
    params: {o: object}
    def: "c151(o)"
  c151:
    params: {o: object}
    def: "c152(o)"
  c152:
    params: {o: object}
    def: "c153(o)"
  c153:
    params: {o: object}
    def: "c154(o)"
  c154:
    params: {o: object}
    def: "c155(o)"
  c155:
    params: {o: object}
    def: "c156(o)"
  c156:
    params: {o: object}
    def: "c157(o)"
  c157:
    params: {o: object}
    def: "c158(o)"
  c158:
    params: {o: object}
    def: "c159(o)"
  c159:
    params: {o: object}
    def: "c160(o)"
  c160:
    params: {o: object}
    def: "c161(o)"
  c161:
    params: {o: object}
    def: "c162(o)"
  c162:
    params: {o: object}
    def: "c163(o)"
  c163:
    params: {o: object}
    def: "c164(o)"
  c164:
    params: {o: object}
    def: "c165(o)"
  c165:
    params: {o: object}
    def: "c166(o)"
  c166:
    params: {o: object}
    def: "c167(o)"
  c167:
    params: {o: object}
    def: "c168(o)"
  c168:
    params: {o: object}
    def: "c169(o)"
  c169:
    params: {o: object}
    def: "c170(o)"
  c170:
    params: {o: object}
    def: "c171(o)"
  c171:
    params: {o: object}
    def: "c172(o)"
  c172:
    params: {o: object}
    def: "c173(o)"
  c173:
    params: {o: object}
    def: "c174(o)"
  c174:
    params: {o: object}
    def: "c175(o)"
  c175:
    params: {o: object}
    def: "c176(o)"
  c176:
    params: {o: object}
    def: "c177(o)"
  c177:
    params: {o: object}
    def: "c178(o)"
  c178:
    params: {o: object}
    def: "c179(o)"
  c179:
    params: {o: object}
    def: "c180(o)"
  c180:
    params: {o: object}
    def: "c181(o)"
  c181:
    params: {o: object}
    def: "c182(o)"
  c182:
    params: {o: object}
    def: "c183(o)"
  c183:
    params: {o: object}
    def: "c184(o)"
  c184:
    params: {o: object}
    def: "c185(o)"
  c185:
    params: {o: object}
    def: "c186(o)"
  c186:
    params: {o: object}
    def: "c187(o)"
  c187:
    params: {o: object}
    def: "c188(o)"
  c188:
    params: {o: object}
    def: "c189(o)"
  c189:
    params: {o: object}
    def: "c190(o)"
  c190:
    params: {o: object}
    def: "c191(o)"
  c191:
    params: {o: object}
    def: "c192(o)"
  c192:
    params: {o: object}
    def: "c193(o)"
  c193:
    params: {o: object}
    def: "c194(o)"
  c194:
    params: {o: object}
    def: "c195(o)"
  c195:
    params: {o: object}
    def: "c196(o)"
  c196:
    params: {o: object}
    def: "c197(o)"
  c197:
    params: {o: object}
    def: "c198(o)"
  c198:
    params: {o: object}
    def: "c199(o)"
  c199:
    params: {o: object}
    def: "c200(o)"
  c200:
    params: {o: object}
    def: "c201(o)"
  c201:
    params: {o: object}
    def: "c202(o)"
  c202:
    params: {o: object}
    def: "c203(o)"
  c203:
    params: {o: object}
    def: "c204(o)"
  c204:
    params: {o: object}
    def: "c205(o)"
  c205:
    params: {o: object}
    def: "c206(o)"
  c206:
    params: {o: object}
    def: "c207(o)"
  c207:
    params: {o: object}
    def: "c208(o)"
  c208:
    params: {o: object}
    def: "c209(o)"
  c209:
    params: {o: object}
    def: "c210(o)"
  c210:
    params: {o: object}
    def: "c211(o)"
  c211:
    params: {o: object}
    def: "c212(o)"
  c212:
    params: {o: object}
    def: "c213(o)"
  c213:
    params: {o: object}
    def: "c214(o)"
  c214:
    params: {o: object}
    def: "c215(o)"
  c215:
    params: {o: object}
    def: "c216(o)"
  c216:
    params: {o: object}
    def: "c217(o)"
  c217:
    params: {o: object}
    def: "c218(o)"
  c218:
    params: {o: object}
    def: "c219(o)"
  c219:
    params: {o: object}
    def: "c220(o)"
  c220:
    params: {o: object}
    def: "c221(o)"
  c221:
    params: {o: object}
    def: "c222(o)"
  c222:
    params: {o: object}
    def: "c223(o)"
  c223:
    params: {o: object}
    def: "c224(o)"
  c224:
    params: {o: object}
    def: "c225(o)"
  c225:
    params: {o: object}
    def: "c226(o)"
  c226:
    params: {o: object}
    def: "c227(o)"
  c227:
    params: {o: object}
    def: "c228(o)"
  c228:
    params: {o: object}
    def: "c229(o)"
  c229:
    params: {o: object}
    def: "c230(o)"
  c230:
    params: {o: object}
    def: "c231(o)"
  c231:
    params: {o: object}
    def: "c232(o)"
  c232:
    params: {o: object}
    def: "c233(o)"
  c233:
    params: {o: object}
    def: "c234(o)"
  c234:
    params: {o: object}
    def: "c235(o)"
  c235:
    params: {o: object}
    def: "c236(o)"
  c236:
    params: {o: object}
    def: "c237(o)"
  c237:
    params: {o: object}
    def: "c238(o)"
  c238:
    params: {o: object}
    def: "c239(o)"
  c239:
    params: {o: object}
    def: "c240(o)"
  c240:
    params: {o: object}
    def: "c241(o)"
  c241:
    params: {o: object}
    def: "c242(o)"
  c242:
    params: {o: object}
    def: "c243(o)"
  c243:
    params: {o: object}
    def: "c244(o)"
  c244:
    params: {o: object}
    def: "c245(o)"
  c245:
    params: {o: object}
    def: "c246(o)"
  c246:
    params: {o: object}
    def: "c247(o)"
  c247:
    params: {o: object}
    def: "c248(o)"
  c248:
    params: {o: object}
    def: "c249(o)"
  c249:
    params: {o: object}
    def: "c250(o)"
  c250:
    params: {o: object}
    def: "c251(o)"
  c251:
    params: {o: object}
    def: "c252(o)"
  c252:
    params: {o: object}
    def: "c253(o)"
  c253:
    params: {o: object}
    def: "c254(o)"
  c254:
    params: {o: object}
    def: "c255(o)"
  c255:
    params: {o: object}
    def: "c256(o)"
  c256:
    params: {o: object}
    def: "c257(o)"
  c257:
    params: {o: object}
    def: "c258(o)"
  c258:
    params: {o: object}
    def: "c259(o)"
  c259:
    params: {o: object}
    def: "c260(o)"
  c260:
    params: {o: object}
    def: "c261(o)"
  c261:
    params: {o: object}
    def: "c262(o)"
  c262:
    params: {o: object}
    def: "c263(o)"
  c263:
    params: {o: object}
    def: "c264(o)"
  c264:
    params: {o: object}
    def: "c265(o)"
  c265:
    params: {o: object}
    def: "c266(o)"
  c266:
    params: {o: object}
    def: "c267(o)"
  c267:
    params: {o: object}
    def: "c268(o)"
  c268:
    params: {o: object}
    def: "c269(o)"
  c269:
    params: {o: object}
    def: "c270(o)"
  c270:
    params: {o: object}
    def: "c271(o)"
  c271:
    params: {o: object}
    def: "c272(o)"
  c272:
    params: {o: object}
    def: "c273(o)"
  c273:
    params: {o: object}
    def: "c274(o)"
  c274:
    params: {o: object}
    def: "c275(o)"
  c275:
    params: {o: object}
    def: "c276(o)"
  c276:
    params: {o: object}
    def: "c277(o)"
  c277:
    params: {o: object}
    def: "c278(o)"
  c278:
    params: {o: object}
    def: "c279(o)"
  c279:
    params: {o: object}
    def: "c280(o)"
  c280:
    params: {o: object}
    def: "c281(o)"
  c281:
    params: {o: object}
    def: "c282(o)"
  c282:
    params: {o: object}
    def: "c283(o)"
  c283:
    params: {o: object}
    def: "c284(o)"
  c284:
    params: {o: object}
    def: "c285(o)"
  c285:
    params: {o: object}
    def: "c286(o)"
  c286:
    params: {o: object}
    def: "c287(o)"
  c287:
    params: {o: object}
    def: "c288(o)"
  c288:
    params: {o: object}
    def: "c289(o)"
  c289:
    params: {o: object}
    def: "c290(o)"
  c290:
    params: {o: object}
    def: "c291(o)"
  c291:
    params: {o: object}
    def: "c292(o)"
  c292:
    params: {o: object}
    def: "c293(o)"
  c293:
    params: {o: object}
    def: "c294(o)"
  c294:
    params: {o: object}
    def: "c295(o)"
  c295:
    params: {o: object}
    def: "c296(o)"
  c296:
    params: {o: object}
    def: "c297(o)"
  c297:
    params: {o: object}
    def: "c298(o)"
  c298:
    params: {o: object}
    def: "c299(o)"
  c299:
    params: {o: object}
    def: "on(o, o)"
